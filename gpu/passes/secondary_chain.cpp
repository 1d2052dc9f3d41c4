// Building the secondary-ray chain and setting its uniforms.
#include "gpu/passes/secondary_chain.h"

#include <algorithm>

#include "render/constants.h"

namespace frep::gpu {

namespace {

const std::pair<std::string, std::string> kHit{"u_hitTex", "hit"}, kNormal{"u_normalTex", "normal"};

}  // namespace

SecondaryPasses secondaryPasses(const Scene& s) {
  SecondaryPasses p;
  p.shadow = s.shadows && !s.lights.empty();
  p.reflect =
      s.reflectionDepth >= 1 && (s.material.reflectivity > 0 || s.material.transparency > 0);
  p.refract = s.refractionDepth >= 1 && s.material.transparency > 0;
  return p;
}

int secondaryTextureCount(const SecondaryPasses& p) {
  return 3 + int(p.shadow) + int(p.reflect) + int(p.refract);
}

PassChain secondaryChain(const hfc::GlslModel& model, Method method,
                         const SecondaryPasses& passes) {
  PassChain chain;
  PassSpec first{"first_hit", {}, {"hit", "normal"}, "", true, {}};
  setRootMethod(first, method);
  chain.add(first, model);
  PassSpec compose{"compose", {kHit, kNormal}, {"color"}, "", modelSDim(model) >= 3, {}};
  auto secondary = [&](const char* name, const char* sampler, const char* tex, const char* define) {
    PassSpec spec{name, {kHit, kNormal}, {tex}, "", true, {}};
    setRootMethod(spec, method);
    chain.add(spec, model);
    compose.inputs.push_back({sampler, tex});
    compose.defines += std::string("#define ") + define + " 1\n";
  };
  if (passes.shadow) secondary("shadow", "u_shadowTex", "shadow", "HF_HAS_SHADOW");
  if (passes.reflect) secondary("reflection", "u_reflectTex", "reflect", "HF_HAS_REFLECT");
  if (passes.refract) secondary("refraction", "u_refractTex", "refract", "HF_HAS_REFRACT");
  chain.add(compose, model);
  return chain;
}

void setSecondaryUniforms(PassChain& chain, const Scene& s, int envUnit, int envSize) {
  const float eps = secondaryRayOffset(s.method.tolerance);
  for (size_t i = 0; i < chain.size(); ++i) {
    const ShaderProgram& p = chain.pass(i).program();
    p.set("u_eps", eps);
    p.set("u_reflectionDepth", s.reflectionDepth);
    p.set("u_refractionDepth", s.refractionDepth);
    p.set("u_reflectivity", s.material.reflectivity);
    p.set("u_transparency", s.material.transparency);
    p.set("u_ior", s.material.ior);
    p.set("u_envSize", envSize);
    p.set("u_envTex", envUnit);
  }
}

}  // namespace frep::gpu
