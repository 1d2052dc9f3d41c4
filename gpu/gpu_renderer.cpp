// GpuRenderer: context + one pass chain per root method (compiled on first use) + read-back
// into a frep::Frame.
#include "gpu/gpu_renderer.h"

#include <chrono>
#include <cmath>
#include <map>
#include <optional>

#include "gpu/context.h"
#include "gpu/gpu_methods.h"
#include "gpu/passes/environment_texture.h"
#include "gpu/passes/guarded_chain.h"
#include "gpu/passes/pass_chain.h"
#include "gpu/passes/secondary_chain.h"
#include "image/environment_loader.h"

namespace frep {

namespace {

class GpuRenderer : public Renderer {
 public:
  // program: when present, the GLSL for each method is emitted from it; otherwise `glsl` is the
  // only model (approximate method, or interval when it defines hf_interval).
  GpuRenderer(std::optional<hfc::Program> program, hfc::GlslModel glsl, const GpuOptions& opts)
      : opts_(opts), program_(std::move(program)), glsl_(std::move(glsl)) {
    context_ = opts_.externalContext;
    if (!context_) {
      try {
        owned_ = gpu::createContext(opts_.context);
      } catch (const gpu::ContextError& e) {
        throw RenderError(e.what());
      }
      context_ = owned_.get();
    }
    context_->makeCurrent();
    chainFor(Method::Approx, {});  // compile errors show here, not at the first frame
  }

  ~GpuRenderer() override {
    try {
      context_->makeCurrent();
    } catch (...) {
      return;  // GL objects die with the context
    }
    textures_.reset();
    env_.reset();
    chains_.clear();
    prunedChain_.reset();
    pruned_ = {};
  }

  Frame render(const Scene& scene, RenderInfo& info) override {
    auto start = std::chrono::steady_clock::now();
    if (scene.width <= 0 || scene.height <= 0) throw RenderError("image size must be positive");
    const PixelWindow window = renderWindow(scene);
    if (!windowFits(window, scene.width, scene.height))
      throw RenderError("the crop window must lie inside the image");
    context_->makeCurrent();
    gpu::MethodChoice choice = gpu::chooseMethod(scene, program_ ? &*program_ : nullptr, glsl_);
    info.methodUsed = methodName(choice.method);
    info.methodReason = choice.reason;
    gpu::SecondaryPasses secondary = gpu::secondaryPasses(scene);
    const gpu::ModelForms forms =
        program_ ? gpu::formsFor(scene, *program_, choice.method) : gpu::ModelForms{};
    gpu::PassChain* pruned =
        choice.method == Method::Approx ? prunedChainFor(scene, secondary, forms) : nullptr;
    gpu::PassChain& chain =
        pruned ? *pruned : chainFor(choice.method, choice.analyticCode, secondary, forms);
    if (pruned) pruned_.bind(chain, kMaskUnit);
    if (choice.method == Method::Analytic) gpu::setAnalyticUniforms(chain, choice.analyticPoly);
    if (!textures_) textures_ = std::make_unique<gpu::RayTextures>();
    if (secondary.any()) bindEnvironment(scene, chain);
    chain.run(scene, *textures_, opts_.tileSize, opts_.submitBudgetMs);
    if (pruned) {
      const hfc::PruneMask& m = pruned_.mask();
      info.cells = static_cast<long>(m.dims()[0]) * m.dims()[1] * m.dims()[2];
      info.tapes = m.guards().empty() ? 1 : m.distinctChoices();
      info.estimatedOpsPerPoint = m.guards().empty() ? m.fullOps() : m.meanOps();
    }
    Frame f = readBack(window.width, window.height, info);
    if (secondary.any()) info.stackOverflows += secondaryStackFull(secondary);
    info.nonFiniteSamples = makeColorFinite(f);
    info.environmentNonFinite = secondary.any() ? envNonFinite_ : 0;
    info.environmentPath = info.environmentNonFinite ? envPath_ : "";
    auto end = std::chrono::steady_clock::now();
    info.device =
        context_->glRenderer() + " (" + context_->kind() + ", " + context_->glVersion() + ")";
    info.milliseconds = std::chrono::duration<double, std::milli>(end - start).count();
    return f;
  }

 private:
  // forms: the optional parts of the model code (gpu::formsFor)
  gpu::PassChain& chainFor(Method method, const std::string& analyticCode,
                           const gpu::SecondaryPasses& secondary = {}, gpu::ModelForms forms = {}) {
    auto key = std::make_pair(method, secondary);
    auto it = chains_.find(key);
    if (it != chains_.end() && it->second.analyticCode == analyticCode && it->second.forms == forms)
      return *it->second.chain;
    hfc::GlslModel model =
        program_ ? gpu::emitForMethod(*program_, method, analyticCode, forms) : glsl_;
    if (opts_.glslHook) opts_.glslHook(model);
    Built b{analyticCode, forms,
            std::make_unique<gpu::PassChain>(secondary.any()
                                                 ? gpu::secondaryChain(model, method, secondary)
                                                 : gpu::primaryChain(model, method))};
    auto& slot = chains_[key] = std::move(b);
    return *slot.chain;
  }

  // The pruned search's chain (guarded_chain.h) when the frame can take it, else nullptr.
  gpu::PassChain* prunedChainFor(const Scene& scene, const gpu::SecondaryPasses& secondary,
                                 gpu::ModelForms forms) {
    if (!program_ || !gpu::PrunedSearch::applies(scene, *program_, secondary.any())) return nullptr;
    const int guards = gpu::PrunedSearch::guardsFor(*program_, opts_.pruneGuards);
    const hfc::PruneMask* mask = pruned_.prepare(*program_, scene, guards);
    if (!mask) return nullptr;
    if (!prunedChain_ || prunedGuards_ != mask->guards() || prunedForms_ != forms) {
      hfc::GlslModel model = gpu::emitForMethod(*program_, Method::Approx, {}, forms);
      const bool guarded = !mask->guards().empty();
      if (guarded) gpu::appendGuardedValue(model, *program_, mask->guards());
      if (opts_.glslHook) opts_.glslHook(model);
      prunedChain_ = std::make_unique<gpu::PassChain>(gpu::guardedPrimaryChain(model, guarded));
      prunedGuards_ = mask->guards();
      prunedForms_ = forms;
    }
    return prunedChain_.get();
  }

  // The environment (cube map loaded once per path, or the procedural default) on its unit.
  void bindEnvironment(const Scene& scene, gpu::PassChain& chain) {
    if (!env_ || envPath_ != scene.environment) {
      EnvironmentMap map;
      if (!scene.environment.empty()) {
        try {
          map = loadEnvironmentMap(scene.environment);
        } catch (const std::exception& e) {
          throw RenderError(std::string("environment: ") + e.what());
        }
      }
      envNonFinite_ = replaceNonFinite(map);
      if (!env_) env_ = std::make_unique<gpu::EnvironmentTexture>();
      env_->upload(map);
      envPath_ = scene.environment;
    }
    glBindTextureUnit(kEnvUnit, env_->id());
    gpu::setSecondaryUniforms(chain, scene, kEnvUnit, env_->size());
  }

  // Interval full-stack events of the secondary passes (channel 1 of shadow, 3 of the others).
  long secondaryStackFull(const gpu::SecondaryPasses& s) {
    long n = 0;
    auto sum = [&](const char* tex, int channel) {
      std::vector<float> v = textures_->readTopDown(tex);
      for (size_t i = channel; i < v.size(); i += 4) n += static_cast<long>(v[i]);
    };
    if (s.shadow) sum("shadow", 1);
    if (s.reflect) sum("reflect", 3);
    if (s.refract) sum("refract", 3);
    return n;
  }

  Frame readBack(int w, int h, RenderInfo& info) {
    std::vector<float> hit = textures_->readTopDown("hit");
    std::vector<float> nrm = textures_->readTopDown("normal");
    std::vector<float> col = textures_->readTopDown("color");
    Frame f;
    f.resize(w, h);
    f.color = std::move(col);
    info.stackOverflows = 0;
    info.loopCapHits = 0;
    for (size_t i = 0; i < f.pixels(); ++i) {
      bool isHit = hit[4 * i + 3] >= 0.0f;
      f.hit[i] = isHit ? 1.0f : 0.0f;
      f.depth[i] = isHit ? hit[4 * i + 3] : INFINITY;
      for (int k = 0; k < 3; ++k) f.normal[3 * i + k] = isHit ? nrm[4 * i + k] : 0.0f;
      // steps: negative = interval full-stack fallback ran; + 0.5 = a loop hit its cap.
      float steps = nrm[4 * i + 3];
      if (steps < 0) ++info.stackOverflows;
      float a = std::fabs(steps);
      if (a - std::floor(a) > 0.25f) ++info.loopCapHits;
      f.steps[i] = std::floor(a);
    }
    return f;
  }

  struct Built {
    std::string analyticCode;
    gpu::ModelForms forms;
    std::unique_ptr<gpu::PassChain> chain;
  };

  GpuOptions opts_;
  std::optional<hfc::Program> program_;
  hfc::GlslModel glsl_;
  std::unique_ptr<gpu::Context> owned_;
  gpu::Context* context_ = nullptr;
  static constexpr int kEnvUnit = 15;  // above every pass's input units
  static constexpr int kMaskUnit = 14;
  gpu::PrunedSearch pruned_;
  std::unique_ptr<gpu::PassChain> prunedChain_;
  std::vector<int> prunedGuards_;  // the guards prunedChain_'s code was emitted for
  gpu::ModelForms prunedForms_;    // the optional parts of prunedChain_'s model code
  std::map<std::pair<Method, gpu::SecondaryPasses>, Built> chains_;
  std::unique_ptr<gpu::RayTextures> textures_;
  std::unique_ptr<gpu::EnvironmentTexture> env_;
  std::string envPath_;
  long envNonFinite_ = 0;  // the loaded map's texels that were NaN or inf (uploaded as 0)
};

}  // namespace

std::unique_ptr<Renderer> makeGpuRendererFromGlsl(const hfc::GlslModel& model,
                                                  const GpuOptions& opts) {
  return std::make_unique<GpuRenderer>(std::nullopt, model, opts);
}

std::unique_ptr<Renderer> makeGpuRenderer(const hfc::Program& program, const std::string& modelFile,
                                          const GpuOptions& opts) {
  hfc::Program p = program;
  if (!modelFile.empty()) p.file = modelFile;
  return std::make_unique<GpuRenderer>(p, hfc::GlslModel{}, opts);
}

size_t gpuBytesPerPixel() { return 3 * 16; }  // hit + normal (ray data, 32) + color (16)

size_t gpuBytesPerPixel(const Scene& scene) {
  // hit + normal + color, plus 16 for each secondary pass's texture (shadow, reflect, refract)
  return 16 * static_cast<size_t>(gpu::secondaryTextureCount(gpu::secondaryPasses(scene)));
}

}  // namespace frep
