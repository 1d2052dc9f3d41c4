// The thin shell (assets/models/tests/thin_shell.hf: a wall 0.01 thick inside the sphere
// r = 3) with its scene's coarse sign-search step 0.5: the approximate method steps over the
// wall on most rays that cross it, the interval method hits every one of them at the outer
// sphere's closed-form depth; with a bisection stack too small for the tolerance the fallback
// search still finds it, and the full stacks are counted.
#include <gtest/gtest.h>

#include <cmath>

#include "render/camera.h"
#include "tests/renderer/assets.h"
#include "tests/renderer/backend.h"

namespace frep::test {
namespace {

class ThinShell : public BackendTest {};

// The outer sphere r = 3 at the origin along the pixel's primary ray: the discriminant of
// |e + t d|^2 = 9 (negative: a miss, small: a silhouette ray) and the entry t.
struct OuterSphere {
  double disc = 0, t = 0;
};

OuterSphere outerSphere(const CameraFrame& cam, const Scene& s, int x, int y) {
  const Vec3 d = primaryDirection(cam, x, y, s.width, s.height);
  const double o[3] = {cam.eye[0], cam.eye[1], cam.eye[2]};
  const double b = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
  const double c = o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - 9.0;
  OuterSphere r;
  r.disc = b * b - c;
  if (r.disc >= 0) r.t = -b - std::sqrt(r.disc);
  return r;
}

TEST_P(ThinShell, CoarseApproxMissesIntervalHits) {
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(compileAsset("models/tests/thin_shell.hf", p, &err)) << err;
  Scene s = loadSceneFile(assetPath("scenes/tests/thin_shell.scene"));
  ASSERT_FLOAT_EQ(s.method.step, 0.5f);
  ASSERT_EQ(s.width, 48);
  auto r = renderer(p, assetPath("models/tests/thin_shell.hf"));
  RenderInfo info;
  s.method.method = Method::Approx;
  const Frame approx = r->render(s, info);
  s.method.method = Method::Interval;
  const Frame interval = r->render(s, info);
  ASSERT_EQ(info.methodUsed, "interval");
  EXPECT_EQ(info.stackOverflows, 0);

  const CameraFrame cam = cameraFrame(s);
  // covered: rays that cross the wall (disc >= 1e-3); interior: those well inside the
  // silhouette (disc >= 0.05)
  int covered = 0, interior = 0, approxCovered = 0, approxInterior = 0, intervalHits = 0;
  int outsideHits = 0;
  double worst = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const size_t i = static_cast<size_t>(y) * s.width + x;
      const OuterSphere o = outerSphere(cam, s, x, y);
      if (o.disc < 0 && interval.hit[i] != 0.0f) ++outsideHits;
      if (o.disc < 1e-3) continue;  // misses the outer sphere or grazes it
      ++covered;
      const bool inner = o.disc >= 0.05;
      interior += inner;
      if (approx.hit[i] != 0.0f) ++approxCovered, approxInterior += inner;
      if (interval.hit[i] != 0.0f) {
        ++intervalHits;
        worst = std::max(worst, std::fabs(interval.depth[i] - o.t));
      }
    }
  ASSERT_GT(covered, 500);
  ASSERT_GT(interior, 300);
  // Half one: the coarse sign search steps over the 0.01 wall on most rays.
  EXPECT_LT(approxCovered, covered / 4) << approxCovered << " of " << covered;
  EXPECT_LT(approxInterior, interior / 2) << approxInterior << " of " << interior;
  // Half two: interval bisection finds it on every ray, at the right depth, and nothing
  // outside the sphere.
  EXPECT_EQ(intervalHits, covered);
  EXPECT_LT(worst, 1e-3);
  EXPECT_EQ(outsideHits, 0);
}

// A stack too small to bisect down to the tolerance: every crossing ray runs the fallback
// search, which is counted (RenderInfo::stackOverflows) and still finds the wall.
TEST_P(ThinShell, FullIntervalStackIsCountedNotMissed) {
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(compileAsset("models/tests/thin_shell.hf", p, &err)) << err;
  Scene s = loadSceneFile(assetPath("scenes/tests/thin_shell.scene"));
  s.width = s.height = 24;
  s.method.method = Method::Interval;
  s.method.intervalStack = 3;
  s.method.step = 0.002f;  // the fallback's sign search, fine enough for the wall
  RenderInfo info;
  const Frame f = render(p, s, &info, assetPath("models/tests/thin_shell.hf"));
  const CameraFrame cam = cameraFrame(s);
  int crossing = 0, hits = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      if (outerSphere(cam, s, x, y).disc < 0.05) continue;
      ++crossing;
      hits += f.hit[static_cast<size_t>(y) * s.width + x] == 1.0f;
    }
  EXPECT_GT(info.stackOverflows, crossing / 2);
  EXPECT_EQ(hits, crossing);
}

FREP_INSTANTIATE_FOR_BACKENDS(ThinShell);

}  // namespace
}  // namespace frep::test
