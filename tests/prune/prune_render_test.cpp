// Pruning changes how much the CPU evaluates, not the picture: every model of assets/models
// (and assets/models/stability, and the peer models of ../shared, when present) rendered with
// method.prune off and on has the same hit mask, depths within 1e-6 relative, normals within 0.01
// degrees and the same colour (docs/ray_methods.md, "Tape pruning per cell", says which of these
// are bit-identical).
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "bench/eval/random_model.h"
#include "cpu/cpu_renderer.h"
#include "hfc/batch/batch_evaluator.h"
#include "hfc/compile.h"
#include "hfc/methods/cell_tapes.h"
#include "render/scene_file.h"
#include "tests/prune/frame_diff.h"

namespace frep::cpu::test {
namespace {

namespace fs = std::filesystem;

Frame render(const hfc::Program& p, Scene s, bool prune, RenderInfo* out = nullptr) {
  s.method.prune = prune;
  auto r = makeCpuRenderer(p, {});
  RenderInfo info;
  Frame f = r->render(s, info);
  if (out) *out = info;
  return f;
}

long checkProgram(const hfc::Program& p, Scene s, const std::string& name, int size = 64) {
  s.width = s.height = size;
  s.method.method = Method::Approx;
  s.method.signGrid = 40;
  RenderInfo infoOff, infoOn;
  const Frame off = render(p, s, false, &infoOff);
  const Frame on = render(p, s, true, &infoOn);
  if (name == "shikki.hf" || name == "prospero" || name == "colonnade") {
    // the pruning took place: many tapes, far fewer ops
    EXPECT_GT(infoOn.tapes, 10);
    EXPECT_LT(infoOn.ops * 3, infoOff.ops);
  }
  const frep::test::FrameDiff d = frep::test::diffFrames(off, on);
  std::printf("%s: %ld hits, max depth %.2g rel, max normal %.2g deg, max colour %.2g\n",
              name.c_str(), d.hits, d.maxDepthRel, d.maxAngleDeg, d.maxColour);
  const std::string model = name;
  EXPECT_EQ(d.maskDiffs, 0) << model;
  EXPECT_EQ(d.depthDiffs, 0) << model << " max " << d.maxDepthRel;
  EXPECT_EQ(d.normalDiffs, 0) << model << " max " << d.maxAngleDeg << " deg";
  EXPECT_EQ(d.colourDiffs, 0) << model << " max " << d.maxColour;
  if (!s.shadows && s.reflectionDepth == 0 && s.refractionDepth == 0) {
    // primary rays: the same image bit for bit (docs/ray_methods.md)
    EXPECT_EQ(d.maxDepthRel, 0) << model;
    EXPECT_EQ(d.maxAngleDeg, 0) << model;
    EXPECT_EQ(d.maxColour, 0) << model;
  }
  return d.hits;
}

// fullSize: the assets render at 64 px, the stability suite's cases at 48.
void checkModel(const fs::path& model, const fs::path& sceneFile, bool fullSize = true) {
  hfc::CompiledModel m = hfc::compileFile(model.string());
  ASSERT_TRUE(m.ok) << model;
  Scene s = fs::exists(sceneFile) ? loadSceneFile(sceneFile.string()) : Scene{};
  checkProgram(m.program, s, model.filename().string(), fullSize ? 64 : 48);
  const std::string name = model.filename().string();
  if (name == "cup.hf" || name == "shikki.hf") {  // shadows, reflection, refraction
    s.shadows = true;
    s.reflectionDepth = s.refractionDepth = 1;
    s.material.reflectivity = s.material.transparency = 0.25f;
    checkProgram(m.program, s, name + " (secondary rays)", 48);
  }
}

TEST(PruneRender, SameImagesOnEveryAssetModel) {
  const fs::path assets(FREP_ASSETS_DIR);
  int models = 0;
  for (const auto& e : fs::directory_iterator(assets / "models")) {
    if (e.path().extension() != ".hf") continue;
    checkModel(e.path(), assets / "scenes" / (e.path().stem().string() + ".scene"));
    ++models;
  }
  EXPECT_GE(models, 5);
}

TEST(PruneRender, SameImagesOnTheStabilitySuite) {
  const fs::path dir = fs::path(FREP_ASSETS_DIR) / "models" / "stability";
  int cases = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".hf") continue;
    ++cases;
    fs::path scene = e.path();
    scene.replace_extension(".scene");
    checkModel(e.path(), scene, false);
  }
  EXPECT_GE(cases, 15);
}

// The peer models of ../shared (bench/render/peer's scenes, at 64 px): the same images, and on
// prospero and colonnade many tapes and a third of the ops or fewer.
TEST(PruneRender, SameImagesOnThePeerModels) {
  const fs::path dir = fs::path(FREP_SHARED_DIR) / "peer-models";
  if (!fs::exists(dir)) GTEST_SKIP() << "no ../shared/peer-models";
  for (const char* name : {"prospero", "colonnade", "bear"}) {
    hfc::CompiledModel m = hfc::compileFile((dir / (std::string(name) + ".vm")).string());
    ASSERT_TRUE(m.ok) << name;
    Scene s = loadSceneFile((fs::path(FREP_PEER_SCENES) / (std::string(name) + ".scene")).string());
    EXPECT_GT(checkProgram(m.program, s, name), 100) << name;
  }
}

// Generated CSG trees of spheres, ellipsoids and blocks (R-functions, min, max): the same
// hits, depths and normals with and without pruning, in the box +-1.2 seen from the front.
TEST(PruneRender, SameImagesOnRandomModels) {
  long hits = 0;
  for (unsigned seed = 11; seed <= 22; ++seed) {
    frep::bench::RandomModel gen(seed);
    hfc::Program p = gen.build(120);
    Scene s;
    s.boxMin = Vec3(-1.2f), s.boxMax = Vec3(1.2f);
    s.camera.eye = Vec3(0.4f, 0.6f, 4.0f), s.camera.target = Vec3(0.0f);
    s.camera.autoFrame = false;
    hits += checkProgram(p, s, "random model " + std::to_string(seed), 48);
  }
  EXPECT_GT(hits, 200);  // many trees are mostly intersections and differences: few hits
}

// The gradient work is counted at the gradient tapes' length: without pruning every gradient
// point runs the full gradient tape; with it, the same points (the refinement is the same)
// run the refinement's pruned gradient tapes, never longer.
TEST(PruneRender, GradientInstructionsAreCounted) {
  const fs::path assets(FREP_ASSETS_DIR);
  hfc::CompiledModel m = hfc::compileFile((assets / "models" / "shikki.hf").string());
  ASSERT_TRUE(m.ok);
  Scene s = loadSceneFile((assets / "scenes" / "shikki.scene").string());
  s.width = s.height = 48;
  s.method.method = Method::Approx;
  RenderInfo off, on;
  render(m.program, s, false, &off);
  render(m.program, s, true, &on);
  const long fullGradient = hfc::BatchEvaluator(m.program).gradientInstructions();
  EXPECT_GT(fullGradient, hfc::evaluationOps(m.program));
  ASSERT_GT(off.gradientPoints, 0);
  EXPECT_LT(off.gradientPoints, off.points);
  EXPECT_EQ(off.gradientInstructions, off.gradientPoints * fullGradient);
  EXPECT_EQ(on.gradientPoints, off.gradientPoints);
  EXPECT_GT(on.gradientInstructions, 0);
  EXPECT_LE(on.gradientInstructions, on.gradientPoints * fullGradient);
}

// A log-sum-exp blend far from one of its shapes: over a box where exp(-30 (x + 2)) is below
// 2^-30 of exp(-30 x), the search's tape drops it and its subtree, the refinement's keeps it,
// and the search's value is the full tape's bit for bit.
TEST(PruneRender, NegligibleExponentialDropsOut) {
  hfc::CompiledModel m = hfc::compileSource(
      "m(x[3], a[1]) { m = -log(exp(-30 * x[1]) + exp(-30 * (x[1] + 2 + sin(x[2] * x[3])))) / 30 "
      "- 0.5; }",
      "lse.hf");
  ASSERT_TRUE(m.ok);
  const hfc::Interval box[3] = {{0.1, 0.3}, {-1, 1}, {-1, 1}};
  int ops[2];
  for (int sign = 0; sign < 2; ++sign) {
    hfc::TapePruner pr(m.program, sign == 1);
    std::vector<uint8_t> choice(pr.prunableCount(), 0);
    pr.choose(box, {}, choice.data());
    ops[sign] = hfc::TapePruner::opCount(pr.prune(choice.data()));
  }
  const int full = hfc::evaluationOps(m.program);
  EXPECT_EQ(ops[0], full);              // exact-choice tapes: the gradient needs the exponential
  EXPECT_LE(ops[1] + 6, full) << full;  // sin, two muls, add, exp, the sum
  hfc::TapePruner pr(m.program, true);
  std::vector<uint8_t> choice(pr.prunableCount(), 0);
  pr.choose(box, {}, choice.data());
  hfc::BatchEvaluator a(m.program), b(pr.prune(choice.data()));
  float xs[64], ys[64], zs[64], fa[64], fb[64];
  for (int i = 0; i < 64; ++i)
    xs[i] = 0.1f + 0.2f * i / 63, ys[i] = std::sin(i * 0.7f), zs[i] = std::cos(i * 1.3f);
  a.eval(xs, ys, zs, fa, 64);
  b.eval(xs, ys, zs, fb, 64);
  for (int i = 0; i < 64; ++i)
    EXPECT_EQ(std::bit_cast<uint32_t>(fa[i]), std::bit_cast<uint32_t>(fb[i]));
}

}  // namespace
}  // namespace frep::cpu::test
