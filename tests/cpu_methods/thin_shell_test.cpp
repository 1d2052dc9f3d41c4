// The thin shell (assets/models/tests/thin_shell.hf, 0.01 thick) with a coarse step 0.5:
// the approximate method misses most of it, the interval method finds every pixel the outer
// sphere covers, at the closed-form depth (the test proves both halves).
#include <gtest/gtest.h>

#include <cmath>

#include "frep/scene/camera.h"
#include "tests/cpu_methods/render_helpers.h"

namespace frep::cpu::test {
namespace {

TEST(ThinShell, CoarseApproxMissesIntervalDoesNot) {
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(compileAsset("models/tests/thin_shell.hf", p, &err)) << err;
  Scene s = loadSceneFile(assetPath("scenes/tests/thin_shell.scene"));
  ASSERT_FLOAT_EQ(s.method.step, 0.5f);
  CameraFrame cam = cameraFrame(s);

  s.method.method = Method::Approx;
  Frame approx = renderWith(p, s, false);
  s.method.method = Method::Interval;
  RenderInfo info;
  Frame interval = renderWith(p, s, false, &info);
  EXPECT_EQ(info.methodUsed, "interval");
  EXPECT_EQ(info.stackOverflows, 0);

  int covered = 0, approxHits = 0, intervalHits = 0, outsideHits = 0;
  double worst = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const size_t i = static_cast<size_t>(y) * s.width + x;
      Vec3 d = primaryDirection(cam, x, y, s.width, s.height);
      const double o[3] = {cam.eye[0], cam.eye[1], cam.eye[2]};
      const double b = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
      const double c = o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - 9.0;
      const double disc = b * b - c;
      if (disc < 1e-3) {  // misses the outer sphere (or grazes it)
        if (disc < 0 && interval.hit[i] != 0.0f) ++outsideHits;
        continue;
      }
      ++covered;
      const double t = -b - std::sqrt(disc);
      if (approx.hit[i] != 0.0f) ++approxHits;
      if (interval.hit[i] != 0.0f) {
        ++intervalHits;
        worst = std::max(worst, std::fabs(interval.depth[i] - t));
      }
    }
  ASSERT_GT(covered, 500);
  // Half one: the coarse sign search steps over the 0.01 shell on most rays.
  EXPECT_LT(approxHits, covered / 4) << approxHits << " of " << covered;
  // Half two: interval bisection finds it on every ray, at the right depth.
  EXPECT_EQ(intervalHits, covered);
  EXPECT_EQ(outsideHits, 0);
  EXPECT_LT(worst, 1e-3);
}

}  // namespace
}  // namespace frep::cpu::test
