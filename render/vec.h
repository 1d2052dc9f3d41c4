// The vector types of the scene and of both renderers' C++ side: GLM's vec3 (dvec3 where the
// reference mode computes in double), so the CPU formulas read like the GLSL passes they
// mirror (gpu/shaders). GLM computes component by component and sums dot() left to right,
// as the hand-written helpers it replaced did, so the same expressions round the same way.
#pragma once

#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/vec3.hpp>
#include <span>

namespace frep {

using Vec3 = glm::vec3;
using DVec3 = glm::dvec3;

// a / |a| computed as a * (1 / |a|); a itself when |a| is 0 (or not a number), where
// glm::normalize would give NaN. The GLSL twin is safeNormalize in gpu/shaders/common.glsl.
inline Vec3 safeNormalize(Vec3 a) {
  const float l = std::sqrt(glm::dot(a, a));
  return l > 0 ? a * (1.0f / l) : a;
}

// A point's coordinates as the hfc evaluators take them.
inline std::span<const double, 3> coords(const DVec3& p) {
  return std::span<const double, 3>(glm::value_ptr(p), 3);
}

}  // namespace frep
