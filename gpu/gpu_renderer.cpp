// GpuRenderer: context + pass chain + read-back into a frep::Frame.
#include "gpu/gpu_renderer.h"

#include <chrono>
#include <cmath>

#include "gpu/context.h"
#include "gpu/passes/pass_chain.h"

namespace frep {

namespace {

class GpuRenderer : public Renderer {
 public:
  GpuRenderer(hfc::GlslModel model, const GpuOptions& opts) : opts_(opts), model_(std::move(model)) {
    if (opts_.glslHook) opts_.glslHook(model_);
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
    chain_ = std::make_unique<gpu::PassChain>(gpu::primaryChain(model_));
  }

  ~GpuRenderer() override {
    try {
      context_->makeCurrent();
    } catch (...) {
      return;  // GL objects die with the context
    }
    textures_.reset();
    chain_.reset();
  }

  Frame render(const Scene& scene, RenderInfo& info) override {
    auto start = std::chrono::steady_clock::now();
    if (scene.width <= 0 || scene.height <= 0) throw RenderError("image size must be positive");
    switch (scene.method.method) {
      case Method::Approx:
        info.methodUsed = "approx";
        info.methodReason = "";
        break;
      case Method::Auto:
        info.methodUsed = "approx";
        info.methodReason = "the GPU backend implements the approximate method";
        break;
      default:
        throw RenderError("the GPU backend has only the approximate method (--method approx)");
    }
    context_->makeCurrent();
    if (!textures_) textures_ = std::make_unique<gpu::RayTextures>();
    chain_->run(scene, *textures_, opts_.tileSize);
    Frame f = readBack(scene.width, scene.height);
    auto end = std::chrono::steady_clock::now();
    info.device = context_->glRenderer() + " (" + context_->kind() + ", " + context_->glVersion() + ")";
    info.milliseconds = std::chrono::duration<double, std::milli>(end - start).count();
    info.loopCapHits = 0;
    info.stackOverflows = 0;
    return f;
  }

 private:
  Frame readBack(int w, int h) {
    std::vector<float> hit = textures_->readTopDown("hit");
    std::vector<float> nrm = textures_->readTopDown("normal");
    std::vector<float> col = textures_->readTopDown("color");
    Frame f;
    f.resize(w, h);
    f.color = std::move(col);
    for (size_t i = 0; i < f.pixels(); ++i) {
      bool isHit = hit[4 * i + 3] >= 0.0f;
      f.hit[i] = isHit ? 1.0f : 0.0f;
      f.depth[i] = isHit ? hit[4 * i + 3] : INFINITY;
      for (int k = 0; k < 3; ++k) f.normal[3 * i + k] = isHit ? nrm[4 * i + k] : 0.0f;
      f.steps[i] = nrm[4 * i + 3];
    }
    return f;
  }

  GpuOptions opts_;
  hfc::GlslModel model_;
  std::unique_ptr<gpu::Context> owned_;
  gpu::Context* context_ = nullptr;
  std::unique_ptr<gpu::PassChain> chain_;
  std::unique_ptr<gpu::RayTextures> textures_;
};

}  // namespace

std::unique_ptr<Renderer> makeGpuRendererFromGlsl(const hfc::GlslModel& model,
                                                  const GpuOptions& opts) {
  return std::make_unique<GpuRenderer>(model, opts);
}

size_t gpuBytesPerPixel() { return 3 * 16; }  // hit + normal (ray data, 32) + color (16)

}  // namespace frep
