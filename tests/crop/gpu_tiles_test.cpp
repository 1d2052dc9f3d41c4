// GPU tiles: the adaptive tile schedule (sizes from measured time per pixel, half the budget per
// submission), and frames drawn in adaptive tiles, fixed tiles and one draw per pass equal bit
// for bit.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "gpu/gpu_renderer.h"
#include "gpu/passes/tile_schedule.h"
#include "tests/renderer/assets.h"
#include "tests/renderer/backend.h"

namespace frep::test {
namespace {

TEST(TileSchedule, SidesFollowTheMeasuredCost) {
  gpu::TileSchedule s(128, 50);
  EXPECT_EQ(s.side(), 128);
  s.measured(128 * 128, 164.0);  // 0.01 ms a pixel: half of 50 ms is 2500 pixels, 50 a side
  EXPECT_NEAR(s.side(), 50, 1);
  s.measured(50 * 50, 2.5);  // ten times faster: the estimate halves towards it, not at once
  EXPECT_GT(s.side(), 50);
  EXPECT_LT(s.side(), 100);
  s.measured(10, 1000.0);  // a very slow tile: the smallest side
  EXPECT_EQ(s.side(), gpu::TileSchedule::kMinSide);
  gpu::TileSchedule fixed(64, 0);
  fixed.measured(64 * 64, 1000.0);
  EXPECT_EQ(fixed.side(), 64);
}

TEST(GpuTiles, AdaptiveFixedAndSingleDrawFramesAreEqual) {
  const Backend& gpuBackend = backendNamed("gpu");
  const std::string why = gpuBackend.unavailable();
  if (!why.empty()) GTEST_SKIP() << why;
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(compileAsset("models/metamorphosis.hf", p, &err)) << err;
  Scene s = sceneFor("models/metamorphosis.hf", 80);
  s.shadows = true;
  const std::string file = assetPath("models/metamorphosis.hf");
  auto frameWith = [&](int tile, double budget) {
    GpuOptions o;
    o.tileSize = tile;
    o.submitBudgetMs = budget;
    RenderInfo info;
    return makeGpuRenderer(p, file, o)->render(s, info);
  };
  const Frame single = frameWith(0, 0);
  const Frame fixed = frameWith(24, 0);
  const Frame adaptive = frameWith(16, 0.01);  // a tiny budget: many tiles of changing sizes
  for (const Frame* f : {&fixed, &adaptive}) {
    ASSERT_EQ(f->color.size(), single.color.size());
    EXPECT_EQ(std::memcmp(f->color.data(), single.color.data(), 4 * single.color.size()), 0);
    EXPECT_EQ(std::memcmp(f->depth.data(), single.depth.data(), 4 * single.depth.size()), 0);
    EXPECT_EQ(std::memcmp(f->normal.data(), single.normal.data(), 4 * single.normal.size()), 0);
  }
}

}  // namespace
}  // namespace frep::test
