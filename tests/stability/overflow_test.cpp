// Float overflow (docs/ray_methods.md, "Float overflow") on the stability suite's overflow
// case: tape pruning leaves the float evaluation's overflow as it is (the approximate method
// draws nothing, pruned or not), no pruning choice rests on a value past float's range or on
// an R-function whose operands' squares overflow, and the CPU's interval method, double,
// draws the reference's mask without splitting any ray to the tolerance.
#include <gtest/gtest.h>

#include <string>

#include "app/compare.h"
#include "cpu/cpu_renderer.h"
#include "hfc/compile.h"
#include "hfc/methods/cell_tapes.h"
#include "render/scene_file.h"
#include "tests/stability/hit_pixels.h"

namespace frep {
namespace {

struct Case {
  hfc::Program program;
  Scene scene;
};

Case load() {
  Case c;
  const std::string path = std::string(FREP_ASSETS_DIR) + "/models/stability/overflow.hf";
  hfc::CompiledModel cm = hfc::compileFile(path);
  EXPECT_TRUE(cm.ok) << path;
  c.program = cm.program;
  c.scene = loadSceneFile(findSceneFor(path));
  c.scene.modelPath = path;
  c.scene.width = c.scene.height = 64;
  return c;
}

TEST(Overflow, PruningKeepsTheFullTapesOverflow) {
  Case c = load();
  Scene s = c.scene;
  s.method.method = Method::Approx;
  for (bool prune : {false, true}) {
    s.method.prune = prune;
    RenderInfo info;
    const Frame f = makeCpuRenderer(c.program, CpuOptions{})->render(s, info);
    EXPECT_EQ(test::hitPixels(f), 0)
        << "prune " << prune << ": 9e40 is inf in float, inf - inf NaN";
  }
}

TEST(Overflow, NoChoiceRestsOnAValuePastFloatRange) {
  Case c = load();
  hfc::TapePruner pruner(c.program, true);
  ASSERT_GT(pruner.prunableCount(), 0);
  std::vector<uint8_t> choice(pruner.prunableCount());
  // Near the centre the sphere's term is inf in float (9e40 - x^2 with x^2 finite) and the
  // slab's R-intersections NaN (their operands' squares, 1e41, overflow): the union is NaN.
  // In double the slab's planes decide its R-intersections; pruned to one plane, the union
  // would be inf, inside, where the full tape has no value.
  const hfc::Interval box[3] = {{-0.1, 0.1}, {-0.1, 0.1}, {-0.1, 0.1}};
  pruner.choose(box, std::vector<double>{0}, choice.data());
  for (size_t k = 0; k < choice.size(); ++k) EXPECT_EQ(choice[k], 0) << "choice " << k;
  // The same structure at a scale float holds is pruned there.
  hfc::CompiledModel small = hfc::compileSource(
      "m(x[3], a[1]) { array c[3]; c = [0, 0, 0];"
      " m = hfSphere(x, c, 3) | ((0.5 - x[2]) & (0.5 + x[2]) & (3.5 - x[1])); }",
      "small.hf");
  ASSERT_TRUE(small.ok);
  hfc::TapePruner p2(small.program, true);
  std::vector<uint8_t> c2(p2.prunableCount());
  p2.choose(box, std::vector<double>{0}, c2.data());
  int made = 0;
  for (uint8_t ch : c2) made += ch != 0;
  EXPECT_GT(made, 0);
}

TEST(Overflow, CpuIntervalIsTheReferenceWithoutSplittingToTheTolerance) {
  Case c = load();
  Scene s = c.scene;
  s.method.method = Method::Interval;
  RenderInfo ii, ri;
  const Frame iv = makeCpuRenderer(c.program, CpuOptions{})->render(s, ii);
  CpuOptions ref;
  ref.reference = true;
  s.method.method = Method::Approx;
  const Frame r = makeCpuRenderer(c.program, ref)->render(s, ri);
  ASSERT_GT(test::hitPixels(r), 64 * 64 / 4);
  const CompareResult cr = compareFrames(iv, r, CompareThresholds{});
  EXPECT_EQ(cr.maskDiff - cr.maskDiffSilhouette, 0);
  // Every ray ended by its enclosures, none after 4 x max_steps ranges (it was every ray).
  EXPECT_EQ(ii.stackOverflows, 0);
}

}  // namespace
}  // namespace frep
