// The chain with secondary rays (paper Figure 2, docs/secondary_rays.md): first_hit, then the
// shadow, reflection and refraction passes the scene needs (each reads the first hit's ray data
// and writes its own texture), then compose, which sums them up into "color".
#pragma once

#include <string>

#include "gpu/passes/pass_chain.h"
#include "render/scene.h"

namespace frep::gpu {

// Which secondary passes a scene runs.
struct SecondaryPasses {
  bool shadow = false;
  bool reflect = false;  // reflection_depth >= 1 and (reflectivity > 0 or transparency > 0)
  bool refract = false;  // refraction_depth >= 1 and transparency > 0
  bool any() const { return shadow || reflect || refract; }
  bool operator==(const SecondaryPasses&) const = default;
  auto operator<=>(const SecondaryPasses&) const = default;
};

SecondaryPasses secondaryPasses(const Scene& scene);

// Texture names each pass writes (for bytes per pixel): hit, normal, [shadow], [reflect],
// [refract], color.
int secondaryTextureCount(const SecondaryPasses& passes);

// first_hit -> [shadow] -> [reflection] -> [refraction] -> compose. Every secondary pass
// compiles the model and the method's root search (both directions); method: never Auto.
PassChain secondaryChain(const hfc::GlslModel& model, Method method, const SecondaryPasses& passes);

// The uniforms only these passes use (eps, depth, material terms, the environment's unit and
// size); call before PassChain::run. envUnit: the texture unit the environment is bound to.
void setSecondaryUniforms(PassChain& chain, const Scene& scene, int envUnit, int envSize);

}  // namespace frep::gpu
