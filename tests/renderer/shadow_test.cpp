// Shadows in the right place on every backend: the scene file's sphere over a plane, where the
// light projects the sphere's centre to a point P of the plane that is in shadow (ambient only)
// around it and lit well away from it (and lit everywhere without `shadows`); and, with every
// root-search method, a sphere over a floor lit from straight above, every floor pixel's colour
// recomputed from the closed-form geometry with render/'s shading.
#include <gtest/gtest.h>

#include <cmath>

#include "render/camera.h"
#include "render/shading.h"
#include "tests/renderer/assets.h"
#include "tests/renderer/backend.h"
#include "tests/renderer/optics.h"

namespace frep::test {
namespace {

// The pixel whose centre ray is nearest to world point q.
void project(const CameraFrame& c, Vec3 q, int w, int h, int& px, int& py) {
  const Vec3 v = q - c.eye;
  const float z = glm::dot(v, c.forward);
  const float u = glm::dot(v, c.right) / z / (c.tanHalfFov * c.aspect);
  const float vv = glm::dot(v, c.up) / z / c.tanHalfFov;
  px = static_cast<int>(std::lround((u + 1.0f) * 0.5f * w - 0.5f));
  py = static_cast<int>(std::lround((1.0f - vv) * 0.5f * h - 0.5f));
}

class Shadow : public BackendTest {};

// assets/scenes/tests/shadow_sphere.scene: the light at (3, 10, 0) projects the sphere centre
// (0, 1.5, 0) onto y = 0 at P = (-0.529, 0, 0).
TEST_P(Shadow, SphereShadowFallsWhereTheLightProjectsIt) {
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(compileAsset("models/tests/shadow_sphere.hf", p, &err)) << err;
  Scene s = loadSceneFile(assetPath("scenes/tests/shadow_sphere.scene"));
  ASSERT_TRUE(s.shadows);
  ASSERT_EQ(s.lights.size(), 1u);
  const Vec3 L = s.lights[0].position, C{0, 1.5f, 0};
  const float k = L[1] / (L[1] - C[1]);
  const Vec3 P = L + (C - L) * k;  // on y = 0
  ASSERT_NEAR(P[1], 0.0f, 1e-5f);

  auto r = renderer(p, assetPath("models/tests/shadow_sphere.hf"));
  RenderInfo info;
  Scene unshadowed = s;
  unshadowed.shadows = false;
  const Frame lit = r->render(unshadowed, info);
  const Frame f = r->render(s, info);
  const CameraFrame cam = cameraFrame(s);
  const Vec3 ambient = s.material.color * s.material.ambient;
  auto check = [&](Vec3 q, bool shadowed) {
    int px, py;
    project(cam, q, s.width, s.height, px, py);
    ASSERT_TRUE(px >= 0 && px < s.width && py >= 0 && py < s.height);
    const size_t i = static_cast<size_t>(py) * s.width + px;
    ASSERT_EQ(f.hit[i], 1.0f);
    // the pixel sees the plane near q
    const Vec3 d = primaryDirection(cam, px, py, s.width, s.height);
    const Vec3 hitP = cam.eye + d * f.depth[i];
    EXPECT_NEAR(hitP[1], 0.0f, 1e-3f);
    EXPECT_LT(std::hypot(hitP[0] - q[0], hitP[2] - q[2]), 0.2f);
    for (int c = 0; c < 3; ++c) {
      if (shadowed)
        EXPECT_NEAR(f.color[4 * i + c], ambient[c], 1e-4f) << "at " << q[0] << "," << q[2];
      else
        EXPECT_NEAR(f.color[4 * i + c], lit.color[4 * i + c], 1e-6f)
            << "at " << q[0] << "," << q[2];
    }
    EXPECT_GT(lit.color[4 * i], ambient[0] + 0.2f);  // without shadows the plane is lit
  };
  check(P, true);
  for (Vec3 off : {Vec3{0.4f, 0, 0}, Vec3{-0.4f, 0, 0}, Vec3{0, 0, 0.4f}, Vec3{0, 0, -0.4f}})
    check(P + off, true);
  for (Vec3 off : {Vec3{2.2f, 0, 0}, Vec3{-2.2f, 0, 0}, Vec3{0, 0, 2.2f}})  // -z: behind the sphere
    check(P + off, false);
}

FREP_INSTANTIATE_FOR_BACKENDS(Shadow);

class ShadowPerMethod : public BackendCaseTest<Method> {};

// A sphere of radius 1 at (0, 1.5, 0) over a floor (top face y = 0), the light straight above:
// floor points whose segment to the light passes through the sphere get only the ambient term.
TEST_P(ShadowPerMethod, FloorPixelsMatchTheClosedFormShading) {
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(
      compileText("m(x[3], a[1]) { array c[3], v[3]; c = [0, 1.5, 0]; v = [-5, -1, -5];\n"
                  "  m = hfSphere(x, c, 1) | hfBlock(x, v, 10, 1, 10); }\n",
                  p, &err))
      << err;
  Scene s = secondaryScene({0, 6, 7}, {0, 0, 0}, 5.5f, testCase());
  s.lights = {Light{{0, 20, 0}, {1, 1, 1}}};
  s.shadows = true;
  const Frame f = render(p, s);
  int shadowed = 0, lit = 0, bad = 0;
  const Vec3 c{0, 1.5f, 0}, L = s.lights[0].position;
  forPixels(s, [&](size_t i, Vec3 d) {
    if (f.hit[i] != 1.0f) return;
    Vec3 q = s.camera.eye + d * f.depth[i];
    // the floor's top face only
    if (std::fabs(q[1]) > 1e-3f || std::fabs(q[0]) > 4.9f || std::fabs(q[2]) > 4.9f) return;
    // distance from the sphere's centre to the segment q -> L
    Vec3 seg = L - q;
    float u = std::clamp(glm::dot(c - q, seg) / glm::dot(seg, seg), 0.0f, 1.0f);
    Vec3 near = q + seg * u;
    float dist = std::sqrt(glm::dot(c - near, c - near));
    if (std::fabs(dist - 1.0f) < 0.03f) return;  // the shadow's edge
    bool blocked = dist < 1.0f;
    bool flags[1] = {blocked};
    Vec3 want = shadeBlinnPhong(s, q, {0, 1, 0}, d, s.material.color, flags);
    (blocked ? shadowed : lit)++;
    if (maxDiff(f, i, want) > 2e-3f) ++bad;
  });
  EXPECT_GT(shadowed, 30);
  EXPECT_GT(lit, 300);
  EXPECT_EQ(bad, 0) << "of " << shadowed << " shadowed and " << lit << " lit floor pixels";
}

FREP_INSTANTIATE_FOR_BACKENDS_AND_CASES(ShadowPerMethod,
                                        testing::Values(Method::Approx, Method::Analytic,
                                                        Method::Interval),
                                        methodCaseName);

}  // namespace
}  // namespace frep::test
