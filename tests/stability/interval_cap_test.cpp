// The interval method's cap on ranges examined per ray (docs/ray_methods.md, "Float
// overflow"): a ray whose enclosures never exclude 0 ends as a miss after the cap, counted,
// and a ray within the cap is unaffected.
#include <gtest/gtest.h>

#include "hfc/methods/interval_ray.h"

namespace hfc {
namespace {

// Enclosures that straddle 0 everywhere and point values that are never inside: the search
// walks every tolerance-wide range of the ray.
IntervalRayHit walkAll(double t1, int maxPops) {
  IntervalRayOptions opt;
  opt.tolerance = 1e-3;
  opt.maxPops = maxPops;
  auto encl = [](double, double, double& lo, double& hi) { lo = -1, hi = 1; };
  auto value = [](double) { return -1.0; };
  return intervalIntersect(encl, value, 0.0, t1, opt);
}

TEST(IntervalCap, UninformativeEnclosuresEndAtTheCap) {
  const IntervalRayHit h = walkAll(10.0, 500);
  EXPECT_FALSE(h.hit);
  EXPECT_TRUE(h.popCapped);
  EXPECT_EQ(h.pops, 500);
}

TEST(IntervalCap, WithoutCapTheWholeRayIsWalked) {
  const IntervalRayHit h = walkAll(1.0, 0);
  EXPECT_FALSE(h.hit);
  EXPECT_FALSE(h.popCapped);
  EXPECT_GT(h.pops, 1000);  // about 2 ranges per tolerance-wide leaf
}

TEST(IntervalCap, HitWithinTheCapIsKept) {
  IntervalRayOptions opt;
  opt.maxPops = 200;
  // f = t - 3 along the ray: inside past t = 3, enclosures exact
  auto encl = [](double a, double b, double& lo, double& hi) { lo = a - 3, hi = b - 3; };
  auto value = [](double t) { return t - 3; };
  const IntervalRayHit h = intervalIntersect(encl, value, 0.0, 10.0, opt);
  EXPECT_TRUE(h.hit);
  EXPECT_FALSE(h.popCapped);
  EXPECT_NEAR(h.t, 3.0, 1e-3);
  EXPECT_LT(h.pops, 200);
}

TEST(IntervalCap, CapIsFourTimesTheSignSearchSteps) {
  EXPECT_EQ(intervalMaxPops(4096), 16384);
  EXPECT_EQ(intervalMaxPops(0), 4);
  EXPECT_EQ(intervalMaxPops(1 << 30), 1 << 30);
}

}  // namespace
}  // namespace hfc
