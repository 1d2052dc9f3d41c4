// Running the passes in order, each reading the textures earlier ones wrote.
#include "gpu/passes/pass_chain.h"

#include <cassert>
#include <cstdlib>

#include "gpu/passes/scene_uniforms.h"

namespace frep::gpu {

int modelSDim(const hfc::GlslModel& model) {
  const std::string key = "#define HF_S_DIM ";
  size_t at = model.code.find(key);
  return at == std::string::npos ? 1 : std::atoi(model.code.c_str() + at + key.size());
}

void setRootMethod(PassSpec& spec, Method method) {
  switch (method) {
    case Method::Approx: spec.aliases["root_method.glsl"] = "root_approx.glsl"; return;
    case Method::Interval:
      spec.defines += "#define HF_METHOD_INTERVAL 1\n";
      spec.aliases["root_method.glsl"] = "root_interval.glsl";
      return;
    case Method::Analytic:
      spec.defines += "#define HF_METHOD_ANALYTIC 1\n";
      spec.aliases["root_method.glsl"] = "root_analytic.glsl";
      return;
    case Method::Auto: break;
  }
  assert(false && "resolve Auto (gpu::chooseMethod) before building a chain");
}

void PassChain::add(const PassSpec& spec, const hfc::GlslModel& model) {
  if (spec.needsModel) {
    passes_.push_back(
        std::make_unique<FullScreenPass>(spec.name, model, spec.defines, spec.aliases));
  } else {
    hfc::GlslModel none;
    none.file = model.file;
    passes_.push_back(std::make_unique<FullScreenPass>(
        spec.name, none, spec.defines + "#define HF_S_DIM 1\n", spec.aliases));
  }
  specs_.push_back(spec);
}

void PassChain::run(const Scene& scene, RayTextures& textures, int tile, double budgetMs) {
  const PixelWindow window = renderWindow(scene);  // the targets hold the window only
  textures.resize(window.width, window.height);
  for (size_t i = 0; i < passes_.size(); ++i) {
    const PassSpec& spec = specs_[i];
    std::vector<PassInput> inputs;
    for (const auto& [sampler, tex] : spec.inputs)
      inputs.push_back({sampler.c_str(), textures.get(tex)});
    std::vector<GLuint> outputs;
    for (const auto& tex : spec.outputs) outputs.push_back(textures.get(tex));
    setSceneUniforms(passes_[i]->program(), scene);
    passes_[i]->run(inputs, outputs, window.width, window.height, tile, budgetMs);
  }
}

PassChain primaryChain(const hfc::GlslModel& model, Method method) {
  PassChain chain;
  PassSpec first{"first_hit", {}, {"hit", "normal"}, "", true, {}};
  setRootMethod(first, method);
  chain.add(first, model);
  // The shade pass calls the model only for its colour s[1..3].
  bool colour = modelSDim(model) >= 3;
  chain.add({"shade", {{"u_hitTex", "hit"}, {"u_normalTex", "normal"}}, {"color"}, "", colour, {}},
            model);
  return chain;
}

}  // namespace frep::gpu
