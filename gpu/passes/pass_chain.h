// The chain of full-screen passes a frame runs (paper Figure 2), wired by texture names: the
// first pass finds the hit, the last writes "color", and secondary-ray passes (shadow,
// reflection, refraction) are inserted between them by naming what they read and write.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gpu/passes/fullscreen_pass.h"
#include "gpu/passes/ray_textures.h"
#include "render/scene.h"

namespace frep::gpu {

struct PassSpec {
  std::string name;                                         // gpu/shaders/<name>.frag.glsl
  std::vector<std::pair<std::string, std::string>> inputs;  // (sampler uniform, texture name)
  std::vector<std::string> outputs;                         // texture names, by location
  std::string defines;                                      // extra #define lines
  bool needsModel = true;  // false: the model's code is left out (faster compiles)
  IncludeAliases aliases;  // e.g. root_method.glsl -> root_interval.glsl
};

// HF_S_DIM as the emitted code defines it (1 when absent).
int modelSDim(const hfc::GlslModel& model);

// Makes a pass that searches roots compile the method's search: root_method.glsl aliased to
// gpu/shaders/root_<method>.glsl, and HF_METHOD_INTERVAL / HF_METHOD_ANALYTIC defined for
// those two. method: resolved (gpu_methods.h), never Auto.
void setRootMethod(PassSpec& spec, Method method);

class PassChain {
 public:
  // Compiles the pass now (throws RenderError with the .hf line on failure).
  void add(const PassSpec& spec, const hfc::GlslModel& model);
  // Runs every pass in order over textures sized to the scene's window (renderWindow).
  // tile, budgetMs: FullScreenPass::run's.
  void run(const Scene& scene, RayTextures& textures, int tile, double budgetMs = 0);
  size_t size() const { return passes_.size(); }
  FullScreenPass& pass(size_t i) { return *passes_[i]; }

 private:
  std::vector<PassSpec> specs_;
  std::vector<std::unique_ptr<FullScreenPass>> passes_;
};

// The primary-ray chain: first_hit -> (hit, normal) -> shade -> color. The model code must
// hold what the method needs (interval: hf_interval; analytic: hfc::emitAnalyticGlsl's part).
// method: never Auto.
PassChain primaryChain(const hfc::GlslModel& model, Method method = Method::Approx);

}  // namespace frep::gpu
