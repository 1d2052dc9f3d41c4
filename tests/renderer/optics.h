// Closed-form optics for the secondary-ray known answers: reflection and refraction
// directions as GLSL computes them, the largest colour difference of a pixel, and a visit of
// every pixel with its primary ray.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "render/camera.h"
#include "render/frame.h"
#include "render/scene.h"
#include "render/scene_file.h"
#include "render/vec.h"

namespace frep::test {

inline Vec3 reflectv(Vec3 d, Vec3 n) { return d - n * (2 * glm::dot(d, n)); }

// GLSL refract: zero on total internal reflection.
inline Vec3 refractv(Vec3 i, Vec3 n, float eta) {
  float c = glm::dot(n, i), k = 1 - eta * eta * (1 - c * c);
  if (k < 0) return {0, 0, 0};
  return i * eta - n * (eta * c + std::sqrt(k));
}

// Schlick's reflectance at a face with normal n for the incoming direction d (f0 0.04).
inline float schlick(Vec3 d, Vec3 n) {
  const float f0 = 0.04f, c = std::clamp(-glm::dot(d, n), 0.0f, 1.0f);
  return f0 + (1 - f0) * std::pow(1 - c, 5.0f);
}

// The largest |difference| of R, G and B between pixel i and colour c.
inline float maxDiff(const Frame& f, size_t i, Vec3 c) {
  float m = 0;
  for (int k = 0; k < 3; ++k) m = std::max(m, std::fabs(f.color[4 * i + k] - c[k]));
  return m;
}

// Visits every pixel with its primary ray (eye, d).
inline void forPixels(const Scene& s, const std::function<void(size_t, Vec3)>& fn) {
  const CameraFrame cf = cameraFrame(s);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      fn(static_cast<size_t>(y) * s.width + x, primaryDirection(cf, x, y, s.width, s.height));
}

// The secondary-ray scenes' base: 64x64, the camera at eye looking at target, the box
// [-box, box]^3, sign-search step 0.02, the given method.
inline Scene secondaryScene(Vec3 eye, Vec3 target, float box, Method method) {
  Scene s;
  s.width = s.height = 64;
  s.camera.autoFrame = false;
  s.camera.eye = eye;
  s.camera.target = target;
  s.boxMin = {-box, -box, -box};
  s.boxMax = {box, box, box};
  s.method.step = 0.02f;
  s.method.method = method;
  return s;
}

// The root-search methods, each secondary scene's case (the scenes are CSGs of quadrics and
// planes, so the analytic method applies); the secondary passes search with the scene's
// method, exit searches included.
inline std::string methodCaseName(Method m) { return methodName(m); }

}  // namespace frep::test
