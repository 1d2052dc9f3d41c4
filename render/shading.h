// Blinn-Phong shading and the background, the reference definition both backends follow
// (gpu/shaders/shading.glsl mirrors this line by line).
#pragma once

#include <algorithm>
#include <cmath>

#include "render/scene.h"
#include "render/vec.h"

namespace frep {

// Background seen along unit direction d: vertical gradient.
inline Vec3 backgroundColor(const Scene& s, Vec3 d) {
  float t = std::clamp(0.5f * (d[1] + 1.0f), 0.0f, 1.0f);
  return s.background * (1.0f - t) + s.backgroundTop * t;
}

// p: hit point; n: unit outward normal (-grad f / |grad f|); d: unit ray direction;
// base: surface colour (model's s[1..3] clamped to 0..1 when sDim >= 3, else material colour).
// shadowed[i] (optional) says light i is blocked.
inline Vec3 shadeBlinnPhong(const Scene& s, Vec3 p, Vec3 n, Vec3 d, Vec3 base,
                            const bool* shadowed = nullptr) {
  const Material& m = s.material;
  if (glm::dot(n, d) > 0) n = -n;  // seen from inside (box-clipped solid)
  Vec3 c = base * m.ambient;
  Vec3 v = -d;
  for (size_t i = 0; i < s.lights.size(); ++i) {
    if (shadowed && shadowed[i]) continue;
    const Light& L = s.lights[i];
    Vec3 l = safeNormalize(L.position - p);
    Vec3 h = safeNormalize(l + v);
    float diff = std::max(0.0f, glm::dot(n, l));
    float spec = diff > 0 ? std::pow(std::max(0.0f, glm::dot(n, h)), m.shininess) : 0.0f;
    c += L.color * (m.diffuse * diff * base + m.specular * spec);
  }
  return glm::clamp(c, 0.0f, 1.0f);
}

}  // namespace frep
