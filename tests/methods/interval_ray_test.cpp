// The interval ray method on closed-form enclosures: exact hits, a thin shell that a coarse
// sign search steps over, the exit mode, and the full-stack fallback.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hfc/methods/interval_ray.h"

namespace {

// f(t) = w^2 - (t - c)^2: inside for |t - c| <= w. Exact enclosure over [a, b].
struct Shell {
  double c, w;
  double value(double t) const { return w * w - (t - c) * (t - c); }
  void encl(double a, double b, double& lo, double& hi) const {
    double da = a - c, db = b - c;
    double maxSq = std::max(da * da, db * db);
    double minSq = (da <= 0 && db >= 0) ? 0.0 : std::min(da * da, db * db);
    lo = w * w - maxSq;
    hi = w * w - minSq;
  }
};

TEST(IntervalRay, FindsNearestRoot) {
  Shell s{10.0, 1.0};
  hfc::IntervalRayOptions opt;
  opt.tolerance = 1e-6;
  auto h = hfc::intervalIntersect(
      [&](double a, double b, double& lo, double& hi) { s.encl(a, b, lo, hi); },
      [&](double t) { return s.value(t); }, 0.0, 40.0, opt);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t, 9.0, 1e-5);
  EXPECT_FALSE(h.stackFull);
}

TEST(IntervalRay, ThinShellCoarseSignSearchMissesIntervalFinds) {
  Shell s{10.013, 0.004};  // 0.008 thick
  // coarse sign search with step 0.05 from 0 never lands inside
  bool signSearchHit = false;
  for (double t = 0; t <= 40; t += 0.05) signSearchHit |= s.value(t) >= 0;
  EXPECT_FALSE(signSearchHit);
  hfc::IntervalRayOptions opt;
  opt.tolerance = 1e-4;
  auto h = hfc::intervalIntersect(
      [&](double a, double b, double& lo, double& hi) { s.encl(a, b, lo, hi); },
      [&](double t) { return s.value(t); }, 0.0, 40.0, opt);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t, 10.009, 2e-4);
}

TEST(IntervalRay, SeekExitFromInside) {
  Shell s{10.0, 3.0};
  hfc::IntervalRayOptions opt;
  opt.tolerance = 1e-6;
  opt.seekExit = true;
  auto h = hfc::intervalIntersect(
      [&](double a, double b, double& lo, double& hi) { s.encl(a, b, lo, hi); },
      [&](double t) { return s.value(t); }, 10.0, 40.0, opt);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t, 13.0, 1e-5);
}

TEST(IntervalRay, FullStackFallsBackAndIsCounted) {
  Shell s{10.0, 1.0};
  hfc::IntervalRayOptions opt;
  opt.tolerance = 1e-9;
  opt.stackDepth = 4;  // far too small for the requested tolerance
  opt.fallbackStep = 0.01;
  auto h = hfc::intervalIntersect(
      [&](double a, double b, double& lo, double& hi) { s.encl(a, b, lo, hi); },
      [&](double t) { return s.value(t); }, 0.0, 40.0, opt);
  ASSERT_TRUE(h.hit);
  EXPECT_TRUE(h.stackFull);
  EXPECT_NEAR(h.t, 9.0, 1e-6);
}

TEST(IntervalRay, MissReturnsNoHit) {
  Shell s{50.0, 1.0};
  hfc::IntervalRayOptions opt;
  auto h = hfc::intervalIntersect(
      [&](double a, double b, double& lo, double& hi) { s.encl(a, b, lo, hi); },
      [&](double t) { return s.value(t); }, 0.0, 40.0, opt);
  EXPECT_FALSE(h.hit);
}

}  // namespace
