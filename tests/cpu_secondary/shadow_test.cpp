// A sphere's shadow on a plane in the right place: the light at (3, 10, 0) projects
// the sphere centre (0, 1.5, 0) onto y = 0 at P = (-0.529, 0, 0); the plane is in shadow
// (ambient only) around P and lit well away from it, and lit everywhere without `shadows`.
#include <gtest/gtest.h>

#include <cmath>

#include "frep/scene/camera.h"
#include "tests/cpu_methods/render_helpers.h"

namespace frep::cpu::test {
namespace {

// The pixel whose centre ray is nearest to world point q.
void project(const CameraFrame& c, Vec3 q, int w, int h, int& px, int& py) {
  const Vec3 v = sub(q, c.eye);
  const float z = dot(v, c.forward);
  const float u = dot(v, c.right) / z / (c.tanHalfFov * c.aspect);
  const float vv = dot(v, c.up) / z / c.tanHalfFov;
  px = static_cast<int>(std::lround((u + 1.0f) * 0.5f * w - 0.5f));
  py = static_cast<int>(std::lround((1.0f - vv) * 0.5f * h - 0.5f));
}

TEST(Shadows, SphereShadowFallsWhereTheLightProjectsIt) {
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(compileAsset("models/tests/shadow_sphere.hf", p, &err)) << err;
  Scene s = loadSceneFile(assetPath("scenes/tests/shadow_sphere.scene"));
  ASSERT_TRUE(s.shadows);
  ASSERT_EQ(s.lights.size(), 1u);
  const Vec3 L = s.lights[0].position, C{0, 1.5f, 0};
  const float k = L[1] / (L[1] - C[1]);
  const Vec3 P = addv(L, scale(sub(C, L), k));  // on y = 0
  ASSERT_NEAR(P[1], 0.0f, 1e-5f);

  Frame lit = [&] {
    Scene s2 = s;
    s2.shadows = false;
    return renderWith(p, s2, false);
  }();
  Frame f = renderWith(p, s, false);
  const CameraFrame cam = cameraFrame(s);
  const Vec3 ambient = scale(s.material.color, s.material.ambient);
  auto check = [&](Vec3 q, bool shadowed) {
    int px, py;
    project(cam, q, s.width, s.height, px, py);
    ASSERT_TRUE(px >= 0 && px < s.width && py >= 0 && py < s.height);
    const size_t i = static_cast<size_t>(py) * s.width + px;
    ASSERT_EQ(f.hit[i], 1.0f);
    // the pixel sees the plane near q
    const Vec3 d = primaryDirection(cam, px, py, s.width, s.height);
    const Vec3 hitP = addv(cam.eye, scale(d, f.depth[i]));
    EXPECT_NEAR(hitP[1], 0.0f, 1e-3f);
    EXPECT_LT(std::hypot(hitP[0] - q[0], hitP[2] - q[2]), 0.2f);
    for (int c = 0; c < 3; ++c) {
      if (shadowed)
        EXPECT_NEAR(f.color[4 * i + c], ambient[c], 1e-4f) << "at " << q[0] << "," << q[2];
      else
        EXPECT_NEAR(f.color[4 * i + c], lit.color[4 * i + c], 1e-6f) << "at " << q[0] << "," << q[2];
    }
    EXPECT_GT(lit.color[4 * i], ambient[0] + 0.2f);  // without shadows the plane is lit
  };
  check(P, true);
  for (Vec3 off : {Vec3{0.4f, 0, 0}, Vec3{-0.4f, 0, 0}, Vec3{0, 0, 0.4f}, Vec3{0, 0, -0.4f}})
    check(addv(P, off), true);
  for (Vec3 off : {Vec3{2.2f, 0, 0}, Vec3{-2.2f, 0, 0}, Vec3{0, 0, 2.2f}})  // -z: behind the sphere
    check(addv(P, off), false);
}

}  // namespace
}  // namespace frep::cpu::test
