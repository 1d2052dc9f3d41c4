// Pruning on the GPU (docs/ray_methods.md, "Tape pruning per cell", GPU): the pruned search
// (samples of proven-outside cells skipped) and the guarded shader (each guarded node taking
// its cell's surviving operand) give the image of the plain search: the same hit mask and
// steps, depths within 1e-6 relative, normals within 0.01 degrees, the same colour. Also the
// prune mask's cells and the guarded emitter's branches on hand-built models.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "gpu/context.h"
#include "gpu/gpu_renderer.h"
#include "hfc/compile.h"
#include "hfc/glsl/guarded_value.h"
#include "hfc/ir/ir.h"
#include "hfc/methods/cell_tapes.h"
#include "hfc/methods/prune_mask.h"
#include "render/scene_file.h"
#include "tests/prune/frame_diff.h"

namespace frep::gpu::test {
namespace {

namespace fs = std::filesystem;

bool haveGl() {
  try {
    createContext(ContextKind::Auto);
    return true;
  } catch (const ContextError&) {
    return false;
  }
}

Frame render(const hfc::Program& p, Scene s, bool prune, int guards, RenderInfo& info) {
  s.method.prune = prune;
  GpuOptions o;
  o.pruneGuards = guards;
  return makeGpuRenderer(p, "", o)->render(s, info);
}

// Renders with pruning off, then on (with `guards` choice bits); returns the hit count.
// infoOn: the pruned frame's (--stats: cells, distinct choices, estimated ops per point).
long check(const hfc::Program& p, Scene s, const std::string& name, int guards, int size = 64,
           RenderInfo* infoOn = nullptr) {
  s.width = s.height = size;
  s.method.method = Method::Approx;
  s.method.signGrid = 40;
  RenderInfo a, b;
  const Frame off = render(p, s, false, 0, a);
  const Frame on = render(p, s, true, guards, b);
  EXPECT_EQ(a.estimatedOpsPerPoint, 0) << name;  // the plain search: no estimate
  EXPECT_GT(b.cells, 0) << name;
  if (infoOn) *infoOn = b;
  const frep::test::FrameDiff d = frep::test::diffFrames(off, on);
  std::printf("%s (%d guards): %ld hits, max depth %.2g rel, max normal %.2g deg, colour %.2g\n",
              name.c_str(), guards, d.hits, d.maxDepthRel, d.maxAngleDeg, d.maxColour);
  EXPECT_EQ(d.maskDiffs, 0) << name;
  EXPECT_EQ(d.stepDiffs, 0) << name;
  EXPECT_EQ(d.depthDiffs, 0) << name << " max " << d.maxDepthRel;
  EXPECT_EQ(d.normalDiffs, 0) << name << " max " << d.maxAngleDeg << " deg";
  EXPECT_EQ(d.colourDiffs, 0) << name << " max " << d.maxColour;
  return d.hits;
}

TEST(GpuPrune, SameImagesOnEveryAssetModel) {
  if (!haveGl()) GTEST_SKIP() << "no GL context";
  const fs::path assets(FREP_ASSETS_DIR);
  int models = 0;
  for (const auto& e : fs::directory_iterator(assets / "models")) {
    if (e.path().extension() != ".hf") continue;
    hfc::CompiledModel m = hfc::compileFile(e.path().string());
    ASSERT_TRUE(m.ok) << e.path();
    const fs::path scene = assets / "scenes" / (e.path().stem().string() + ".scene");
    const Scene s = fs::exists(scene) ? loadSceneFile(scene.string()) : Scene{};
    EXPECT_GT(check(m.program, s, e.path().filename().string(), 0), 50) << e.path();
    ++models;
  }
  EXPECT_GE(models, 5);
}

// The guarded shader with every choice it can take, on the model it is meant for.
TEST(GpuPrune, GuardedShaderSameImageOnShikki) {
  if (!haveGl()) GTEST_SKIP() << "no GL context";
  const fs::path assets(FREP_ASSETS_DIR);
  hfc::CompiledModel m = hfc::compileFile((assets / "models" / "shikki.hf").string());
  ASSERT_TRUE(m.ok);
  ASSERT_TRUE(hfc::guardedValueApplies(m.program));
  const Scene s = loadSceneFile((assets / "scenes" / "shikki.scene").string());
  RenderInfo info;
  EXPECT_GT(check(m.program, s, "shikki.hf", hfc::PruneMask::kMaxGuards, 48, &info), 300);
  // --stats: the masks leave far fewer ops than the full tape's 431, in many distinct choices
  EXPECT_GT(info.estimatedOpsPerPoint, 10);
  EXPECT_LT(info.estimatedOpsPerPoint, 0.5 * hfc::evaluationOps(m.program));
  EXPECT_GT(info.tapes, 10);
}

// f = (sphere r 1 at -2) | (sphere r 1 at +2), each sphere its own 7 ops.
hfc::Program twoSpheres() {
  hfc::Program p;
  hfc::Builder b(p);
  auto sphere = [&](double cx) {
    hfc::ValueId dx = b.sub(b.input(0), b.constant(cx));
    hfc::ValueId r2 =
        b.add(b.add(b.mul(dx, dx), b.mul(b.input(1), b.input(1))), b.mul(b.input(2), b.input(2)));
    return b.sub(b.constant(1.0), r2);
  };
  const hfc::ValueId left = sphere(-2.0), right = sphere(2.0);
  p.result = b.binary(hfc::Op::ROr, left, right);
  return p;
}

TEST(GpuPrune, MaskSkipsFarCellsAndChoosesTheNearSphere) {
  const hfc::Program p = twoSpheres();
  const double lo[3] = {-4, -2, -2}, hi[3] = {4, 2, 2};
  hfc::SignGridOptions go;
  go.resolution = 32;
  const hfc::SignGrid grid = hfc::SignGrid::build(p, {}, lo, hi, go);
  hfc::PruneMaskOptions mo;
  mo.maxGuards = 8;
  const hfc::PruneMask mask = hfc::PruneMask::build(p, {}, grid, mo);
  ASSERT_FALSE(mask.empty());
  ASSERT_EQ(mask.guards().size(), 1u);  // the one R-function
  const int* d = mask.dims();
  auto cell = [&](double x, double y, double z) {
    const double q[3] = {x, y, z};
    size_t idx[3];
    for (int a = 0; a < 3; ++a) idx[a] = static_cast<size_t>((q[a] - lo[a]) / mask.cellSize()[a]);
    return &mask.words()[((idx[2] * d[1] + idx[1]) * d[0] + idx[0]) * hfc::PruneMask::kWords];
  };
  EXPECT_GE(cell(0.0, 1.9, 1.9)[0], 1u);  // far from both spheres: skipped
  // on the left sphere's surface the left operand (a) decides, on the right one's b
  EXPECT_EQ(cell(-2.0, 0.99, 0.0)[0], 0u);
  EXPECT_EQ(cell(-2.0, 0.99, 0.0)[1] & 3u, 1u);
  EXPECT_EQ(cell(2.0, 0.99, 0.0)[1] & 3u, 2u);
  EXPECT_LT(mask.meanOps(), mask.fullOps());
}

TEST(GpuPrune, GuardedEmitterBranchesEachSide) {
  const hfc::Program p = twoSpheres();
  int guard = -1;
  for (size_t i = 0; i < p.code.size(); ++i)
    if (p.code[i].op == hfc::Op::ROr) guard = static_cast<int>(i);
  ASSERT_GE(guard, 0);
  const std::string code = hfc::emitGuardedValue(p, {guard});
  EXPECT_NE(code.find("float hf_value_guarded(vec3 p, uvec3 m)"), std::string::npos);
  // one branch per sphere, skipped where the other one survives
  EXPECT_NE(code.find(" != 2u) {"), std::string::npos) << code;
  EXPECT_NE(code.find(" != 1u) {"), std::string::npos) << code;
  const hfc::GuardedOps ops = hfc::guardedOps(p, {guard});
  EXPECT_EQ(ops.total, 15);
  EXPECT_EQ(ops.unguarded, 1);  // the R-function; each sphere is in its branch
  EXPECT_EQ(hfc::guardedOps(p, {}).unguarded, 15);
}

}  // namespace
}  // namespace frep::gpu::test
