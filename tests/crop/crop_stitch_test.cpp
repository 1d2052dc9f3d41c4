// Scene::crop on every backend: an image cut into windows of uneven sizes and offsets (not on
// the CPU tiles' or packets' grid), each rendered alone and copied into place, equals the
// whole render in every layer bit for bit, with primary rays only and with secondary rays;
// a window outside the image is refused.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "tests/renderer/assets.h"
#include "tests/renderer/backend.h"

namespace frep::test {
namespace {

struct CropCase {
  const char* name;
  bool secondary;
};

std::string cropCaseName(const CropCase& c) { return c.name; }

class CropStitch : public BackendCaseTest<CropCase> {};

// Copies window w of `part` into the whole-image frame `whole`.
void paste(Frame& whole, const Frame& part, const PixelWindow& w) {
  for (int y = 0; y < w.height; ++y)
    for (int x = 0; x < w.width; ++x) {
      const size_t d = static_cast<size_t>(w.y + y) * whole.width + (w.x + x);
      const size_t s = static_cast<size_t>(y) * part.width + x;
      for (int k = 0; k < 4; ++k) whole.color[4 * d + k] = part.color[4 * s + k];
      for (int k = 0; k < 3; ++k) whole.normal[3 * d + k] = part.normal[3 * s + k];
      whole.depth[d] = part.depth[s], whole.hit[d] = part.hit[s], whole.steps[d] = part.steps[s];
    }
}

// The first pixel where two layers differ in their bits, or -1.
long firstDifference(const std::vector<float>& a, const std::vector<float>& b, int perPixel) {
  if (a.size() != b.size()) return 0;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(&a[i], &b[i], sizeof(float)) != 0) return static_cast<long>(i / perPixel);
  return -1;
}

TEST_P(CropStitch, WindowsPutTogetherEqualTheWholeRender) {
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(compileAsset("models/metamorphosis.hf", p, &err)) << err;
  Scene s = sceneFor("models/metamorphosis.hf", 96);
  s.width = 100;  // not square, not a multiple of the tile or packet size
  if (testCase().secondary) {
    s.shadows = true;
    s.reflectionDepth = 1;
    s.refractionDepth = 1;
    s.material.reflectivity = 0.3f;
    s.material.transparency = 0.3f;
  }
  auto r = renderer(p, assetPath("models/metamorphosis.hf"));
  RenderInfo info;
  const Frame whole = r->render(s, info);
  long hits = 0;
  for (float h : whole.hit) hits += h > 0.5f;
  ASSERT_GT(hits, 500) << "the test needs a model in view";

  const std::vector<int> xs{0, 7, 37, 64, 100}, ys{0, 5, 50, 77, 96};
  Frame stitched;
  stitched.resize(s.width, s.height);
  for (size_t j = 0; j + 1 < ys.size(); ++j)
    for (size_t i = 0; i + 1 < xs.size(); ++i) {
      Scene c = s;
      c.crop = {xs[i], ys[j], xs[i + 1] - xs[i], ys[j + 1] - ys[j]};
      const Frame part = r->render(c, info);
      ASSERT_EQ(part.width, c.crop.width);
      ASSERT_EQ(part.height, c.crop.height);
      paste(stitched, part, c.crop);
    }
  EXPECT_EQ(firstDifference(whole.hit, stitched.hit, 1), -1);
  EXPECT_EQ(firstDifference(whole.depth, stitched.depth, 1), -1);
  EXPECT_EQ(firstDifference(whole.normal, stitched.normal, 3), -1);
  EXPECT_EQ(firstDifference(whole.steps, stitched.steps, 1), -1);
  EXPECT_EQ(firstDifference(whole.color, stitched.color, 4), -1);

  // One pixel alone, and the whole image again after the crops (the renderer's state kept).
  Scene one = s;
  one.crop = {61, 40, 1, 1};
  const Frame px = r->render(one, info);
  ASSERT_EQ(px.pixels(), 1u);
  const size_t at = 40 * static_cast<size_t>(s.width) + 61;
  EXPECT_EQ(std::memcmp(&px.color[0], &whole.color[4 * at], 4 * sizeof(float)), 0);
  EXPECT_EQ(std::memcmp(&px.depth[0], &whole.depth[at], sizeof(float)), 0);
  const Frame again = r->render(s, info);
  EXPECT_EQ(firstDifference(whole.color, again.color, 4), -1);
}

TEST_P(CropStitch, WindowOutsideTheImageIsRefused) {
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(
      compileText("ball(x[3], a[1]) { ball = 1 - x[1]*x[1] - x[2]*x[2] - x[3]*x[3]; }", p, &err))
      << err;
  Scene s;
  s.width = s.height = 32;
  s.crop = {20, 0, 13, 8};
  auto r = renderer(p);
  RenderInfo info;
  EXPECT_THROW(r->render(s, info), RenderError);
}

FREP_INSTANTIATE_FOR_BACKENDS_AND_CASES(CropStitch,
                                        testing::Values(CropCase{"primary", false},
                                                        CropCase{"secondary", true}),
                                        cropCaseName);

}  // namespace
}  // namespace frep::test
