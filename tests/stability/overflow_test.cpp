// Float overflow (docs/ray_methods.md, "Float overflow") on the stability suite's overflow
// case: a float sample with no finite value is evaluated again in double, so the approximate
// and interval methods draw the reference's mask on both backends, with tape pruning on and
// off giving the same frame; no pruning choice rests on a value past float's range or on an
// R-function whose operands' squares overflow; the CPU's interval method splits no ray to the
// tolerance.
#include <gtest/gtest.h>

#include <string>

#include "app/compare.h"
#include "cpu/cpu_renderer.h"
#include "gpu/gpu_renderer.h"
#include "hfc/compile.h"
#include "hfc/methods/cell_tapes.h"
#include "render/scene_file.h"
#include "tests/renderer/backend.h"
#include "tests/stability/hit_pixels.h"

namespace frep {
namespace {

struct Case {
  hfc::Program program;
  Scene scene;
  std::string path;
};

Case load() {
  Case c;
  c.path = std::string(FREP_ASSETS_DIR) + "/models/stability/overflow.hf";
  hfc::CompiledModel cm = hfc::compileFile(c.path);
  EXPECT_TRUE(cm.ok) << c.path;
  c.program = cm.program;
  c.scene = loadSceneFile(findSceneFor(c.path));
  c.scene.modelPath = c.path;
  c.scene.width = c.scene.height = 64;
  return c;
}

// The reference (double) frame of the case: the solid, 42.8% of the pixels.
Frame reference(const Case& c) {
  Scene s = c.scene;
  s.method.method = Method::Approx;
  CpuOptions ref;
  ref.reference = true;
  RenderInfo ri;
  return makeCpuRenderer(c.program, ref)->render(s, ri);
}

long interiorErrors(const Frame& a, const Frame& b) {
  const CompareResult r = compareFrames(a, b, CompareThresholds{});
  return r.maskDiff - r.maskDiffSilhouette;
}

bool sameFrame(const Frame& a, const Frame& b) {
  return a.hit == b.hit && a.depth == b.depth && a.normal == b.normal && a.color == b.color;
}

// Approx and interval on one backend: the reference's mask, pruning on and off the same frame.
void expectReferenceMask(const std::string& backend) {
  Case c = load();
  const Frame r = reference(c);
  ASSERT_GT(test::hitPixels(r), 64 * 64 / 4);
  for (Method m : {Method::Approx, Method::Interval}) {
    Frame frames[2];
    for (bool prune : {false, true}) {
      Scene s = c.scene;
      s.method.method = m;
      s.method.prune = prune;
      RenderInfo info;
      frames[prune] = backend == "cpu"
                          ? makeCpuRenderer(c.program, CpuOptions{})->render(s, info)
                          : test::backendNamed(backend).make(c.program, c.path)->render(s, info);
      const std::string what =
          backend + " " + hfc::rayMethodName(m) + " prune " + (prune ? "on" : "off");
      // before: approx drew nothing on both backends (every float sample NaN), and so did
      // the GPU's interval method
      EXPECT_GT(test::hitPixels(frames[prune]), 64 * 64 / 4) << what;
      EXPECT_EQ(interiorErrors(frames[prune], r), 0) << what;
      if (m == Method::Approx) {
        // the hit is the bisected bracket's inside end and the normal the double gradient's
        // there (with the R-functions' gradient free of cancellation): the reference's normals
        const CompareResult cr = compareFrames(frames[prune], r, CompareThresholds{});
        EXPECT_LT(cr.normalOver, cr.bothHit / 100) << what << ": normals against the reference";
      }
      EXPECT_EQ(info.stackOverflows, 0) << what << ": no ray split to the tolerance";
    }
    EXPECT_TRUE(sameFrame(frames[0], frames[1]))
        << backend << " " << hfc::rayMethodName(m) << ": pruning changed the frame";
  }
}

TEST(Overflow, CpuApproxAndIntervalDrawTheReferenceMask) { expectReferenceMask("cpu"); }

TEST(Overflow, GpuApproxAndIntervalDrawTheReferenceMask) {
  test::skipUnlessAvailable(test::backendNamed("gpu"));
  if (IsSkipped()) return;
  expectReferenceMask("gpu");
}

// The GPU's guarded shader (pruned branches per cell, off by default) gives the same frame.
TEST(Overflow, GpuGuardedSearchIsThePlainOne) {
  test::skipUnlessAvailable(test::backendNamed("gpu"));
  if (IsSkipped()) return;
  Case c = load();
  Scene s = c.scene;
  s.method.method = Method::Approx;
  RenderInfo pi, gi;
  s.method.prune = false;
  const Frame plain = test::backendNamed("gpu").make(c.program, c.path)->render(s, pi);
  s.method.prune = true;
  GpuOptions o;
  o.pruneGuards = 48;
  const Frame guarded = makeGpuRenderer(c.program, c.path, o)->render(s, gi);
  EXPECT_GT(test::hitPixels(guarded), 64 * 64 / 4);
  EXPECT_TRUE(sameFrame(plain, guarded));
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

}  // namespace
}  // namespace frep
