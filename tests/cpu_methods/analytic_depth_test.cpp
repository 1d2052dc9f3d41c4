// The CPU's analytic method in reference mode (double) against closed forms: sphere,
// ellipsoid, torus and the cup straight down its axis, depths within 1e-6 relative and every
// pixel's hit or miss right. (The float path, on every backend, is
// tests/renderer/analytic_depth_test.cpp.)
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "render/camera.h"
#include "tests/cpu_methods/render_helpers.h"
#include "tests/renderer/closed_forms.h"

namespace frep::cpu::test {
namespace {

using frep::test::ClosedForm;

struct Checked {
  int compared = 0, mismatched = 0;
  double worst = 0;
};

// Renders s in reference mode with --method analytic and compares each hit depth with closed.
Checked compare(const std::string& model, Scene s, const ClosedForm& closed) {
  hfc::Program p;
  std::string err;
  EXPECT_TRUE(compileAsset(model, p, &err)) << err;
  s.method.method = Method::Analytic;
  RenderInfo info;
  Frame f = renderWith(p, s, true, &info);
  EXPECT_EQ(info.methodUsed, "analytic");
  CameraFrame cam = cameraFrame(s);
  Checked c;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const size_t i = static_cast<size_t>(y) * s.width + x;
      Vec3 d = primaryDirection(cam, x, y, s.width, s.height);
      const double od[3] = {cam.eye[0], cam.eye[1], cam.eye[2]}, dd[3] = {d[0], d[1], d[2]};
      float t0, t1;
      double t = 0;
      const bool inBox = clipToBox(cam.eye, d, s.boxMin, s.boxMax, t0, t1);
      const bool want = inBox && closed(od, dd, t0, t1, t) && t <= t1;
      if (want != (f.hit[i] != 0.0f)) {
        ++c.mismatched;
        continue;
      }
      if (!want) continue;
      ++c.compared;
      c.worst = std::max(c.worst, std::fabs(f.depth[i] - t) / t);
    }
  return c;
}

Scene sceneFor(const std::string& model, int size) {
  Scene s = loadSceneFile(findSceneFor(assetPath(model)));
  s.width = s.height = size;
  return s;
}

// The ellipsoid (p - c)^T diag(w) (p - c) <= 1.
ClosedForm ellipsoid(std::array<double, 3> c, std::array<double, 3> w) {
  return [c, w](const double* o, const double* d, double, double, double& t) {
    return frep::test::ellipsoidEntry(c.data(), w.data(), o, d, t);
  };
}

TEST(AnalyticReference, SphereMatchesClosedForm) {
  Checked r = compare("models/sphere.hf", sceneFor("models/sphere.hf", 32),
                      ellipsoid({0, 0, 0}, {1.0 / 16, 1.0 / 16, 1.0 / 16}));
  EXPECT_GT(r.compared, 200);
  EXPECT_EQ(r.mismatched, 0);
  EXPECT_LT(r.worst, 1e-6);
}

TEST(AnalyticReference, EllipsoidMatchesClosedForm) {
  Checked r = compare("models/ellipsoid.hf", sceneFor("models/ellipsoid.hf", 32),
                      ellipsoid({1, 0.5, -0.5}, {1.0 / 36, 1.0 / 9, 1.0 / 16}));
  EXPECT_GT(r.compared, 200);
  EXPECT_EQ(r.mismatched, 0);
  EXPECT_LT(r.worst, 1e-6);
}

TEST(AnalyticReference, TorusMatchesExactRoot) {
  // hfTorusY(x, 0, R = 5, r = 1.5): (sqrt(x^2 + z^2) - 5)^2 + y^2 <= 1.5^2.
  auto g = [](const double* p) {
    const double q = std::sqrt(p[0] * p[0] + p[2] * p[2]) - 5;
    return 2.25 - q * q - p[1] * p[1];
  };
  Checked r = compare("models/torus.hf", sceneFor("models/torus.hf", 32),
                      [&](const double* o, const double* d, double t0, double t1, double& t) {
                        return frep::test::scanRoot(g, o, d, t0, t1, t);
                      });
  EXPECT_GT(r.compared, 200);
  EXPECT_LE(r.mismatched, 2);  // grazing rays the 1e-3 scan may miss
  EXPECT_LT(r.worst, 1e-6);
}

TEST(AnalyticReference, CupAxisRaysHitTheInnerBowl) {
  // Straight down the cup's axis: every ray enters the shell at the far root of the inner
  // sphere |p - (0, 3.5, 0)| = 5.56.
  Scene s = sceneFor("models/cup.hf", 24);
  s.camera.autoFrame = false;
  s.camera.eye = {0, 20, 0};
  s.camera.target = {0, -1, 0};
  s.camera.up = {0, 0, -1};
  s.camera.fovDeg = 6;
  const double c[3] = {0, 3.5, 0};
  Checked r =
      compare("models/cup.hf", s, [&](const double* o, const double* d, double, double, double& t) {
        return frep::test::sphereExit(c, 5.56, o, d, t);
      });
  EXPECT_EQ(r.compared, 24 * 24);
  EXPECT_EQ(r.mismatched, 0);
  EXPECT_LT(r.worst, 1e-6);
}

}  // namespace
}  // namespace frep::cpu::test
