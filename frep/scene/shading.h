// Blinn-Phong shading and the background, the reference definition both backends follow
// (gpu/shaders/shading.glsl mirrors this line by line).
#pragma once

#include <algorithm>
#include <cmath>

#include "frep/scene/camera.h"
#include "frep/scene/scene.h"

namespace frep {

// Background seen along unit direction d: vertical gradient.
inline Vec3 backgroundColor(const Scene& s, Vec3 d) {
  float t = std::clamp(0.5f * (d[1] + 1.0f), 0.0f, 1.0f);
  return addv(scale(s.background, 1.0f - t), scale(s.backgroundTop, t));
}

// p: hit point; n: unit outward normal (-grad f / |grad f|); d: unit ray direction;
// base: surface colour (model's s[1..3] clamped to 0..1 when sDim >= 3, else material colour).
// shadowed[i] (optional) says light i is blocked.
inline Vec3 shadeBlinnPhong(const Scene& s, Vec3 p, Vec3 n, Vec3 d, Vec3 base,
                            const bool* shadowed = nullptr) {
  const Material& m = s.material;
  if (dot(n, d) > 0) n = scale(n, -1.0f);  // seen from inside (box-clipped solid)
  Vec3 c = scale(base, m.ambient);
  Vec3 v = scale(d, -1.0f);
  for (size_t i = 0; i < s.lights.size(); ++i) {
    if (shadowed && shadowed[i]) continue;
    const Light& L = s.lights[i];
    Vec3 l = normalize(sub(L.position, p));
    Vec3 h = normalize(addv(l, v));
    float diff = std::max(0.0f, dot(n, l));
    float spec = diff > 0 ? std::pow(std::max(0.0f, dot(n, h)), m.shininess) : 0.0f;
    for (int k = 0; k < 3; ++k) c[k] += L.color[k] * (m.diffuse * diff * base[k] + m.specular * spec);
  }
  for (int k = 0; k < 3; ++k) c[k] = std::clamp(c[k], 0.0f, 1.0f);
  return c;
}

}  // namespace frep
