// The layer comparison on synthetic frames: identical frames pass; injected differences are
// counted, located and classified (silhouette or not), and fail the right measure.
#include <gtest/gtest.h>

#include <cmath>

#include "app/compare.h"

namespace frep {
namespace {

// A disc of radius r in a w x w frame: hit inside, depth 10, normal (0,0,1), white.
Frame disc(int w, float r) {
  Frame f;
  f.resize(w, w);
  for (int y = 0; y < w; ++y)
    for (int x = 0; x < w; ++x) {
      size_t i = static_cast<size_t>(y) * w + x;
      float dx = x + 0.5f - w / 2.0f, dy = y + 0.5f - w / 2.0f;
      bool hit = dx * dx + dy * dy < r * r;
      f.hit[i] = hit;
      f.depth[i] = hit ? 10.0f : INFINITY;
      f.normal[3 * i + 2] = hit ? 1.0f : 0.0f;
      for (int k = 0; k < 3; ++k) f.color[4 * i + k] = hit ? 0.8f : 0.1f;
      f.color[4 * i + 3] = 1;
    }
  return f;
}

size_t at(const Frame& f, int x, int y) { return static_cast<size_t>(y) * f.width + x; }

TEST(Compare, IdenticalFramesPass) {
  Frame a = disc(100, 30);
  CompareResult r = compareFrames(a, a);
  EXPECT_TRUE(r.pass());
  EXPECT_EQ(r.maskDiff, 0);
  EXPECT_EQ(r.depthOver, 0);
  EXPECT_EQ(r.normalOver, 0);
  EXPECT_EQ(r.colorOver, 0);
  EXPECT_GT(r.bothHit, 2500);
  EXPECT_EQ(r.depth.value, 0);
  EXPECT_NE(formatReport(r, {}).find("PASS"), std::string::npos);
}

TEST(Compare, MaskDisagreementOnTheSilhouetteIsAllowedInSmallShare) {
  Frame a = disc(100, 30), b = a;
  // Flip one pixel just outside the disc's edge in b: on the silhouette.
  size_t edge = at(b, 50 + 30, 50);
  ASSERT_EQ(a.hit[edge], 0.0f);
  ASSERT_EQ(a.hit[at(a, 79, 50)], 1.0f);
  b.hit[edge] = 1;
  b.depth[edge] = 10;
  CompareResult r = compareFrames(a, b);
  EXPECT_EQ(r.maskDiff, 1);
  EXPECT_EQ(r.maskDiffSilhouette, 1);
  EXPECT_TRUE(r.maskOk);  // 1 of 10000 pixels = 0.01% <= 0.1%
}

TEST(Compare, InteriorMaskHoleFailsAndIsLocated) {
  Frame a = disc(100, 30), b = a;
  b.hit[at(b, 50, 50)] = 0;  // a hole in the middle: all 8 neighbours hit in both images
  CompareResult r = compareFrames(a, b);
  EXPECT_EQ(r.maskDiff, 1);
  EXPECT_EQ(r.maskDiffSilhouette, 0);
  EXPECT_EQ(r.maskInterior.x, 50);
  EXPECT_EQ(r.maskInterior.y, 50);
  EXPECT_FALSE(r.maskOk);
  EXPECT_FALSE(r.pass());
  CompareThresholds loose;
  loose.maskOnlySilhouette = false;
  EXPECT_TRUE(compareFrames(a, b, loose).maskOk);
}

TEST(Compare, TooManySilhouetteDisagreementsFail) {
  Frame a = disc(100, 30), b = disc(100, 31);  // a ring of disagreement, all on the edge
  CompareResult r = compareFrames(a, b);
  EXPECT_GT(r.maskDiff, 10);
  EXPECT_EQ(r.maskDiffSilhouette, r.maskDiff);
  EXPECT_FALSE(r.maskOk);  // well over 0.1% of the pixels
}

TEST(Compare, DepthErrorShareAndMaximum) {
  Frame a = disc(100, 30), b = a;
  // 0.1% of hit pixels may exceed 1e-4: one pixel of ~2800 is within, four are not.
  b.depth[at(b, 50, 50)] = 10.0f * (1 + 5e-4f);
  CompareResult r1 = compareFrames(a, b);
  EXPECT_EQ(r1.depthOver, 1);
  EXPECT_TRUE(r1.depthOk);
  EXPECT_NEAR(r1.depth.value, 5e-4, 1e-6);
  EXPECT_EQ(r1.depth.x, 50);
  EXPECT_EQ(r1.depth.y, 50);
  for (int k = 1; k <= 4; ++k) b.depth[at(b, 50 + k, 50)] = 10.0f * (1 + 2e-4f);
  CompareResult r5 = compareFrames(a, b);
  EXPECT_EQ(r5.depthOver, 5);
  EXPECT_FALSE(r5.depthOk);
  EXPECT_FALSE(r5.pass());
  b.depth = a.depth;
  b.depth[at(b, 40, 40)] = 10.0f * (1 + 5e-5f);  // under the bound: not counted
  EXPECT_EQ(compareFrames(a, b).depthOver, 0);
}

TEST(Compare, NormalAngle) {
  Frame a = disc(100, 30), b = a;
  int n = static_cast<int>(compareFrames(a, a).bothHit);
  int over = n / 100 + 1;  // just more than the 1% allowed
  int changed = 0;
  for (size_t i = 0; i < b.pixels() && changed < over; ++i)
    if (b.hit[i] > 0.5f) {
      float ang = 2.0f * static_cast<float>(M_PI) / 180.0f;  // 2 degrees
      b.normal[3 * i] = std::sin(ang);
      b.normal[3 * i + 2] = std::cos(ang);
      ++changed;
    }
  CompareResult r = compareFrames(a, b);
  EXPECT_EQ(r.normalOver, over);
  EXPECT_NEAR(r.normal.value, 2.0, 1e-3);
  EXPECT_FALSE(r.normalOk);
  CompareThresholds t;
  t.maxNormalDeg = 2.5;
  EXPECT_TRUE(compareFrames(a, b, t).normalOk);
}

TEST(Compare, ColourAndNonFinite) {
  Frame a = disc(20, 6), b = a;
  for (int k = 0; k < 10; ++k) b.color[4 * k] += 0.5f;  // 10 of 400 pixels: 2.5% > 1%
  CompareResult r = compareFrames(a, b);
  EXPECT_EQ(r.colorOver, 10);
  EXPECT_FALSE(r.colorOk);
  EXPECT_NEAR(r.color.value, 0.5, 1e-6);
  Frame c = a;
  c.normal[3 * at(c, 10, 10)] = NAN;
  CompareResult rn = compareFrames(a, c);
  EXPECT_EQ(rn.nonFinite, 1);
  EXPECT_EQ(rn.normalOver, 1);
}

TEST(Compare, SizeMismatchThrows) {
  EXPECT_THROW(compareFrames(disc(10, 3), disc(12, 3)), std::invalid_argument);
}

TEST(Compare, DiffImageMarksDisagreements) {
  Frame a = disc(100, 30), b = a;
  b.hit[at(b, 50, 50)] = 0;     // interior: red
  b.hit[at(b, 80, 50)] = 1;     // silhouette: yellow
  b.depth[at(b, 40, 50)] = 11;  // depth: blue
  Frame d = diffImage(a, b);
  auto rgb = [&](int x, int y) {
    size_t i = at(d, x, y);
    return std::array<float, 3>{d.color[4 * i], d.color[4 * i + 1], d.color[4 * i + 2]};
  };
  EXPECT_EQ(rgb(50, 50), (std::array<float, 3>{1, 0, 0}));
  EXPECT_EQ(rgb(80, 50), (std::array<float, 3>{1, 1, 0}));
  EXPECT_EQ(rgb(40, 50)[2], 1.0f);
  EXPECT_LT(rgb(45, 45)[0], 0.3f);  // agreeing: dimmed copy
}

}  // namespace
}  // namespace frep
