// Primary-ray generation and box clipping, shared by both backends (the GLSL passes use the
// same formulas: gpu/shaders/common.glsl), so GPU and CPU renders agree pixel for pixel.
#pragma once

#include <algorithm>
#include <cmath>

#include "render/scene.h"
#include "render/vec.h"

namespace frep {

// Half the vertical field of view in radians.
inline float halfFovRadians(float fovDeg) { return 0.5f * fovDeg * 3.14159265f / 180.0f; }

// The camera basis: forward, right, up (unit), and tan(fov/2).
struct CameraFrame {
  Vec3 eye, forward, right, up;
  float tanHalfFov, aspect;
};

// When camera.autoFrame is set, the eye looks at the box centre from the front-right-top,
// far enough that the box's bounding sphere fits the vertical field of view.
inline CameraFrame cameraFrame(const Scene& s) {
  Camera c = s.camera;
  if (c.autoFrame) {
    Vec3 centre = (s.boxMin + s.boxMax) * 0.5f;
    float radius = 0.5f * glm::length(s.boxMax - s.boxMin);
    float dist = radius / std::sin(halfFovRadians(c.fovDeg)) * 1.02f;
    c.target = centre;
    c.eye = centre + safeNormalize(Vec3{0.55f, 0.45f, 1.0f}) * dist;
    c.up = {0, 1, 0};
  }
  CameraFrame f;
  f.eye = c.eye;
  f.forward = safeNormalize(c.target - c.eye);
  f.right = safeNormalize(glm::cross(f.forward, c.up));
  f.up = glm::cross(f.right, f.forward);
  f.tanHalfFov = std::tan(halfFovRadians(c.fovDeg));
  f.aspect = static_cast<float>(s.width) / static_cast<float>(s.height);
  return f;
}

// Unit direction through the centre of pixel (px, py); py counts rows from the top.
inline Vec3 primaryDirection(const CameraFrame& f, int px, int py, int width, int height) {
  float u = (2.0f * (px + 0.5f) / width - 1.0f) * f.tanHalfFov * f.aspect;
  float v = (1.0f - 2.0f * (py + 0.5f) / height) * f.tanHalfFov;
  return safeNormalize(f.forward + (f.right * u + f.up * v));
}

// primaryDirection for n pixels at once (structure of arrays): the same arithmetic lane by
// lane, written so that the compiler vectorises it (the divisions and square roots then
// overlap instead of waiting on each other). Bit-identical to primaryDirection wherever
// floating-point contraction is off, as in the renderers.
inline void primaryDirections(const CameraFrame& f, const int* px, const int* py, int n, int width,
                              int height, float* dx, float* dy, float* dz) {
  for (int i = 0; i < n; ++i) {
    const float u = (2.0f * (px[i] + 0.5f) / width - 1.0f) * f.tanHalfFov * f.aspect;
    const float v = (1.0f - 2.0f * (py[i] + 0.5f) / height) * f.tanHalfFov;
    const float x = f.forward[0] + (f.right[0] * u + f.up[0] * v);
    const float y = f.forward[1] + (f.right[1] * u + f.up[1] * v);
    const float z = f.forward[2] + (f.right[2] * u + f.up[2] * v);
    const float l = std::sqrt(x * x + y * y + z * z);
    const float inv = 1.0f / l;
    const bool unit = l > 0;
    const float ux = x * inv, uy = y * inv, uz = z * inv;  // computed either way: a select
    dx[i] = unit ? ux : x, dy[i] = unit ? uy : y, dz[i] = unit ? uz : z;
  }
}

// Slab test: the ray's parameter range inside the box; false when it misses.
inline bool clipToBox(Vec3 o, Vec3 d, Vec3 bmin, Vec3 bmax, float& t0, float& t1) {
  t0 = 0.0f;
  t1 = INFINITY;
  for (int k = 0; k < 3; ++k) {
    float inv = 1.0f / d[k];
    float ta = (bmin[k] - o[k]) * inv, tb = (bmax[k] - o[k]) * inv;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1;
}

// clipToBox for n rays at once (structure of arrays): the same arithmetic lane by lane,
// written so that the compiler vectorises it. A ray misses the box where t0 > t1.
inline void clipToBoxes(int n, const float* ox, const float* oy, const float* oz, const float* dx,
                        const float* dy, const float* dz, Vec3 bmin, Vec3 bmax, float* t0,
                        float* t1) {
  for (int i = 0; i < n; ++i) {
    const float o[3] = {ox[i], oy[i], oz[i]}, d[3] = {dx[i], dy[i], dz[i]};
    float a = 0.0f, b = INFINITY;
    for (int k = 0; k < 3; ++k) {
      const float inv = 1.0f / d[k];
      const float ta = (bmin[k] - o[k]) * inv, tb = (bmax[k] - o[k]) * inv;
      const float lo = ta > tb ? tb : ta, hi = ta > tb ? ta : tb;  // the swap
      a = a < lo ? lo : a;                                         // std::max(a, lo)
      b = hi < b ? hi : b;                                         // std::min(b, hi)
    }
    t0[i] = a, t1[i] = b;
  }
}

}  // namespace frep
