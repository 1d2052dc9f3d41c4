// The orbit camera's moves, as rotations of the eye about the target.
#include "viewer/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include "render/camera.h"

namespace frep::viewer {

namespace {

// v rotated by `rad` about the unit axis k (Rodrigues).
Vec3 rotate(Vec3 v, Vec3 k, float rad) {
  const float c = std::cos(rad), s = std::sin(rad);
  return v * c + glm::cross(k, v) * s + k * (glm::dot(k, v) * (1 - c));
}

constexpr float kDegree = 3.14159265f / 180.0f;

}  // namespace

OrbitCamera::OrbitCamera(const Scene& scene) {
  CameraFrame f = cameraFrame(scene);
  const Camera& c = scene.camera;
  eye_ = f.eye;
  // The auto camera looks at the box centre; an explicit one at its target.
  target_ = c.autoFrame ? (scene.boxMin + scene.boxMax) * 0.5f : c.target;
  up_ = c.autoFrame ? Vec3{0, 1, 0} : c.up;
  fovDeg_ = c.fovDeg;
}

void OrbitCamera::orbit(float degX, float degY) {
  const Vec3 up = safeNormalize(up_);
  Vec3 offset = eye_ - target_;
  offset = rotate(offset, up, -degX * kDegree);
  const Vec3 right = safeNormalize(glm::cross(-offset, up));
  Vec3 turned = rotate(offset, right, -degY * kDegree);
  // Stop short of the poles, where up and the view direction would meet.
  const float cosUp = glm::dot(safeNormalize(turned), up);
  if (std::fabs(cosUp) < 0.995f) offset = turned;
  eye_ = target_ + offset;
}

void OrbitCamera::pan(float dx, float dy) {
  const Vec3 offset = eye_ - target_;
  const float dist = glm::length(offset);
  const Vec3 forward = safeNormalize(-offset);
  const Vec3 right = safeNormalize(glm::cross(forward, up_));
  const Vec3 up = glm::cross(right, forward);
  const float height = 2 * dist * std::tan(halfFovRadians(fovDeg_));
  const Vec3 move = (right * -dx + up * dy) * height;
  eye_ += move;
  target_ += move;
}

void OrbitCamera::zoom(float factor) {
  if (!(factor > 0)) return;
  eye_ = target_ + (eye_ - target_) / factor;
}

void OrbitCamera::frame(Vec3 boxMin, Vec3 boxMax) {
  const Vec3 centre = (boxMin + boxMax) * 0.5f;
  const float radius = 0.5f * glm::length(boxMax - boxMin);
  const float dist = radius / std::sin(halfFovRadians(fovDeg_)) * 1.02f;
  const Vec3 dir = safeNormalize(eye_ - target_);
  target_ = centre;
  eye_ = centre + dir * dist;
}

void OrbitCamera::apply(Scene& scene) const {
  scene.camera.eye = eye_;
  scene.camera.target = target_;
  scene.camera.up = up_;
  scene.camera.fovDeg = fovDeg_;
  scene.camera.autoFrame = false;
}

}  // namespace frep::viewer
