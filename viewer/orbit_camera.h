// The viewer's camera: eye, target and up, turned about the target (orbit), slid in the view
// plane (pan), moved along the view (zoom), fitted to a box (F) and reset to the scene's (R).
// It writes an explicit camera into the scene, so a saved view renders the same.
#pragma once

#include "render/scene.h"

namespace frep::viewer {

class OrbitCamera {
 public:
  OrbitCamera() = default;
  // The scene's camera (the auto camera's eye and target where the scene has autoFrame).
  explicit OrbitCamera(const Scene& scene);

  // Turns about the target: degX about the up axis, degY about the view's right axis (kept
  // short of the poles).
  void orbit(float degX, float degY);
  // Slides eye and target in the view plane by dx, dy view heights at the target distance.
  void pan(float dx, float dy);
  // Moves the eye towards the target: the distance is divided by factor (> 0).
  void zoom(float factor);
  // Looks at the box's centre from the current direction, far enough that the box's bounding
  // sphere fits the vertical field of view (the auto camera's distance).
  void frame(Vec3 boxMin, Vec3 boxMax);

  void apply(Scene& scene) const;  // the camera as explicit eye/target/up/fov

  Vec3 eye() const { return eye_; }
  Vec3 target() const { return target_; }

 private:
  Vec3 eye_{0, 0, 30}, target_{0}, up_{0, 1, 0};
  float fovDeg_ = 40;
};

}  // namespace frep::viewer
