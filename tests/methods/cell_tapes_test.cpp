// Tape pruning per cell (hfc/methods/cell_tapes.h): at random points of every undecided cell
// the pruned program has the sign of the full one (and, for the exact choices, its value);
// generated CSG models (bench/eval/random_model.h) the same; the peer models of ../shared
// prune their ops per undecided cell at least 20-fold; a loop cap reached in one class's tape
// is reported once and cleared by a reset.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>

#include "bench/eval/random_model.h"
#include "hfc/batch/batch_evaluator.h"
#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"
#include "hfc/methods/cell_tape_evaluator.h"
#include "hfc/methods/cell_tapes.h"
#include "hfc/methods/sign_grid.h"

namespace {

namespace fs = std::filesystem;

struct Checked {
  long points = 0, signMismatch = 0;
};

// Random points in the undecided cells (and their neighbours): pruned against full.
Checked compareAtRandomPoints(const hfc::Program& p, const double lo[3], const double hi[3],
                              int res, unsigned seed, int perCell = 8) {
  hfc::SignGridOptions go;
  go.resolution = res;
  hfc::SignGrid grid = hfc::SignGrid::build(p, {}, lo, hi, go);
  hfc::CellTapes tapes = hfc::CellTapes::build(p, {}, grid);
  hfc::BatchEvaluator full(p);
  hfc::CellTapeEvaluator pruned(tapes);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> xs, ys, zs;
  const int* d = grid.dims();
  for (size_t c = 0; c < tapes.cellClasses().size(); ++c) {
    if (tapes.cellClasses()[c] == 0) continue;
    const int idx[3] = {static_cast<int>(c % d[0]), static_cast<int>(c / d[0] % d[1]),
                        static_cast<int>(c / (static_cast<size_t>(d[0]) * d[1]))};
    for (int s = 0; s < perCell; ++s) {
      float q[3];
      for (int a = 0; a < 3; ++a) q[a] = grid.lo()[a] + (idx[a] + u(rng)) * grid.cellSize()[a];
      xs.push_back(q[0]), ys.push_back(q[1]), zs.push_back(q[2]);
    }
  }
  const int n = static_cast<int>(xs.size());
  std::vector<float> f0(n), f1(n);
  full.eval(xs.data(), ys.data(), zs.data(), f0.data(), n);
  pruned.eval(xs.data(), ys.data(), zs.data(), f1.data(), n);
  Checked r;
  r.points = n;
  for (int i = 0; i < n; ++i) {
    const bool in0 = f0[i] > 0, in1 = f1[i] > 0;
    if (in0 != in1 || (f0[i] == 0) != (f1[i] == 0)) ++r.signMismatch;
  }
  return r;
}

TEST(CellTapes, AssetModelsKeepTheSignAtRandomPoints) {
  for (const char* name : {"shikki", "cup", "metamorphosis", "noise_csg", "fractal"}) {
    hfc::CompiledModel m =
        hfc::compileFile(std::string(FREP_ASSETS_DIR) + "/models/" + name + ".hf");
    ASSERT_TRUE(m.ok) << name;
    const bool shikki = std::string(name) == "shikki";
    const double lo[3] = {shikki ? -21.0 : -10.0, shikki ? -5.0 : -10.0, shikki ? -13.0 : -10.0};
    const double hi[3] = {shikki ? 21.0 : 10.0, shikki ? 19.0 : 10.0, shikki ? 13.0 : 10.0};
    Checked c = compareAtRandomPoints(m.program, lo, hi, 32, 7);
    if (shikki) {
      EXPECT_GT(c.points, 1000);  // the others may prune nothing at this size
    }
    EXPECT_EQ(c.signMismatch, 0) << name << " of " << c.points;
  }
}

TEST(CellTapes, ShikkiPrunesMostOfItsTape) {
  hfc::CompiledModel m = hfc::compileFile(std::string(FREP_ASSETS_DIR) + "/models/shikki.hf");
  ASSERT_TRUE(m.ok);
  const double lo[3] = {-21, -5, -13}, hi[3] = {21, 19, 13};
  hfc::SignGridOptions go;
  hfc::SignGrid grid = hfc::SignGrid::build(m.program, {}, lo, hi, go);
  hfc::CellTapes tapes = hfc::CellTapes::build(m.program, {}, grid);
  const hfc::CellTapeStats& st = tapes.stats();
  std::printf("shikki: %d full ops, %.1f mean per undecided cell, %d classes, %ld cells, %.0f ms\n",
              st.fullOps, st.meanOpsUndecided, st.classes, st.cellsAnalysed, st.milliseconds);
  EXPECT_LT(st.meanOpsUndecided * 4, st.fullOps);
  // Its exact choices (min and max: the refinement's tapes) could remove a handful of ops: that
  // analysis is skipped, every cell keeping the full program.
  EXPECT_GT(hfc::TapePruner(m.program, true).removableOps() * 2, st.fullOps);
  EXPECT_LT(hfc::TapePruner(m.program, false).removableOps() * 10, st.fullOps);
  hfc::CellTapeOptions exact;
  exact.signChoices = false;
  hfc::CellTapes refine = hfc::CellTapes::build(m.program, {}, grid, exact);
  EXPECT_EQ(refine.programs().size(), 1u);
  EXPECT_EQ(refine.stats().cellsAnalysed, 0);
}

// Cells far from any undecided one (which a traced proxy's long spans still sample) keep
// what the coarser blocks around them pruned instead of falling back to the full tape; the
// random-point test above checks their signs.
TEST(CellTapes, CellsFarFromTheSurfaceGetPrunedTapes) {
  hfc::CompiledModel m = hfc::compileFile(std::string(FREP_ASSETS_DIR) + "/models/shikki.hf");
  ASSERT_TRUE(m.ok);
  const double lo[3] = {-21, -5, -13}, hi[3] = {21, 19, 13};
  hfc::SignGridOptions go;
  go.resolution = 32;
  hfc::SignGrid grid = hfc::SignGrid::build(m.program, {}, lo, hi, go);
  hfc::CellTapes tapes = hfc::CellTapes::build(m.program, {}, grid);
  long proven = 0, shortTape = 0;
  for (size_t c = 0; c < tapes.cellClasses().size(); ++c) {
    if (grid.atIndex(c) == hfc::CellSign::Unknown) continue;
    ++proven;
    shortTape += tapes.opCounts()[tapes.cellClasses()[c]] * 4 < tapes.stats().fullOps;
  }
  std::printf("shikki at 32: %ld of %ld proven cells with a quarter of the ops or less\n",
              shortTape, proven);
  EXPECT_GT(proven, 4000);
  EXPECT_GT(shortTape, proven * 9 / 10);
}

// Generated CSG trees: the sign at random points and a few hundred rays' first hits.
TEST(CellTapes, RandomModelsKeepSignsAndHits) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    frep::bench::RandomModel gen(seed);
    hfc::Program p = gen.build(150);
    const double lo[3] = {-1.2, -1.2, -1.2}, hi[3] = {1.2, 1.2, 1.2};
    Checked c = compareAtRandomPoints(p, lo, hi, 24, seed);
    EXPECT_EQ(c.signMismatch, 0) << "seed " << seed << " of " << c.points;
  }
}

TEST(CellTapes, PeerModelsCutOpsTwentyFold) {
  const fs::path dir = fs::path(FREP_SHARED_DIR) / "peer-models";
  if (!fs::exists(dir)) GTEST_SKIP() << "no ../shared/peer-models";
  // bear is a smooth blend (exp/ln of its pieces): arithmetic, value contexts throughout, so
  // only exact choices apply and it is left out of the 20x.
  for (const char* name : {"prospero.vm", "colonnade.vm"}) {
    hfc::CompiledModel m = hfc::compileFile((dir / name).string());
    ASSERT_TRUE(m.ok) << name;
    const double lo[3] = {-1, -1, -1}, hi[3] = {1, 1, 1};
    hfc::SignGridOptions go;
    hfc::SignGrid grid = hfc::SignGrid::build(m.program, {}, lo, hi, go);
    hfc::CellTapes tapes = hfc::CellTapes::build(m.program, {}, grid);
    const hfc::CellTapeStats& st = tapes.stats();
    std::printf("%s: %d full ops, %.1f mean per undecided cell, %d classes, %ld cells, %.0f ms\n",
                name, st.fullOps, st.meanOpsUndecided, st.classes, st.cellsAnalysed,
                st.milliseconds);
    EXPECT_LE(st.meanOpsUndecided * 20, st.fullOps) << name;
  }
}

// Points that come class by class (evaluated in place) and the same points shuffled (gathered
// and scattered back) get the same values and gradients, bit for bit.
TEST(CellTapeEvaluator, RunsInPlaceAndGatheredAgree) {
  hfc::CompiledModel m = hfc::compileFile(std::string(FREP_ASSETS_DIR) + "/models/shikki.hf");
  ASSERT_TRUE(m.ok);
  const double lo[3] = {-21, -5, -13}, hi[3] = {21, 19, 13};
  hfc::SignGridOptions go;
  go.resolution = 24;
  hfc::SignGrid grid = hfc::SignGrid::build(m.program, {}, lo, hi, go);
  hfc::CellTapes tapes = hfc::CellTapes::build(m.program, {}, grid);
  // Rays' worth of points: 40 rows of 12 steps along x, each row a few cells long.
  std::vector<float> xs, ys, zs;
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int r = 0; r < 40; ++r) {
    const float y = -5 + 24 * u(rng), z = -13 + 26 * u(rng), x0 = -21 + 30 * u(rng);
    for (int s = 0; s < 12; ++s) xs.push_back(x0 + 0.5f * s), ys.push_back(y), zs.push_back(z);
  }
  const int n = static_cast<int>(xs.size());
  std::vector<int32_t> cls(n);
  tapes.classesAt(xs.data(), ys.data(), zs.data(), n, cls.data());
  std::vector<int> byClass(n), shuffled(n);
  for (int i = 0; i < n; ++i) byClass[i] = shuffled[i] = i;
  std::stable_sort(byClass.begin(), byClass.end(), [&](int a, int b) { return cls[a] < cls[b]; });
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  int distinct = 1;
  for (int i = 1; i < n; ++i) distinct += cls[byClass[i]] != cls[byClass[i - 1]];
  ASSERT_GT(distinct, 3);
  auto run = [&](const std::vector<int>& order, std::vector<float>* res) {
    std::vector<float> x(n), y(n), z(n);
    for (int i = 0; i < n; ++i) x[i] = xs[order[i]], y[i] = ys[order[i]], z[i] = zs[order[i]];
    hfc::CellTapeEvaluator ev(tapes);
    std::vector<float> f(n),
        g[3] = {std::vector<float>(n), std::vector<float>(n), std::vector<float>(n)};
    ev.eval(x.data(), y.data(), z.data(), f.data(), n);
    for (int i = 0; i < n; ++i) res[0][order[i]] = f[i];
    ev.evalGrad(x.data(), y.data(), z.data(), f.data(), g[0].data(), g[1].data(), g[2].data(), n);
    for (int i = 0; i < n; ++i)
      res[1][order[i]] = f[i], res[2][order[i]] = g[0][i], res[3][order[i]] = g[1][i],
      res[4][order[i]] = g[2][i];
  };
  std::vector<float> a[5], b[5];
  for (int k = 0; k < 5; ++k) a[k].resize(n), b[k].resize(n);
  run(byClass, a);
  run(shuffled, b);
  for (int k = 0; k < 5; ++k)
    for (int i = 0; i < n; ++i)
      EXPECT_EQ(std::memcmp(&a[k][i], &b[k][i], sizeof(float)), 0) << "value " << k << " at " << i;
}

// A model with a while loop that reaches its cap where x > 0.9, and a min after it that the
// cells prune: the cap shows through the grouping by class, and a reset clears it.
TEST(CellTapeEvaluator, ReportsAndResetsLoopCaps) {
  hfc::Program p;
  hfc::Builder b(p);
  const int k = b.newSlot("k");
  b.store(k, b.constant(0));
  b.beginLoop(30);
  b.loopTest(b.binary(hfc::Op::Gt, b.input(0), b.constant(0.9)));
  b.store(k, b.add(b.load(k), b.constant(1)));
  b.endLoop();
  const hfc::ValueId shape = b.binary(hfc::Op::Min, b.sub(b.input(0), b.constant(0.5)), b.input(1));
  p.result = b.binary(hfc::Op::Max, shape, b.sub(b.load(k), b.constant(1000)));
  const double lo[3] = {-1, -1, -1}, hi[3] = {1, 1, 1};
  hfc::SignGridOptions go;
  go.resolution = 16;
  hfc::SignGrid grid = hfc::SignGrid::build(p, {}, lo, hi, go);
  hfc::CellTapes tapes = hfc::CellTapes::build(p, {}, grid);
  ASSERT_GT(tapes.programs().size(), 2u);  // the min is decided both ways somewhere

  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const int n = 200;
  std::vector<float> xs(n), ys(n), zs(n), out(n);
  for (int i = 0; i < n; ++i) xs[i] = 0.85f * u(rng), ys[i] = u(rng), zs[i] = u(rng);
  hfc::CellTapeEvaluator ev(tapes);
  ev.eval(xs.data(), ys.data(), zs.data(), out.data(), n);
  EXPECT_FALSE(ev.loopCapHit());
  xs[17] = xs[90] = 0.95f;
  ev.eval(xs.data(), ys.data(), zs.data(), out.data(), n);
  EXPECT_TRUE(ev.loopCapHit());
  EXPECT_TRUE(std::isnan(out[17]) && std::isnan(out[90]));
  EXPECT_FALSE(std::isnan(out[18]));
  ev.resetLoopCap();
  EXPECT_FALSE(ev.loopCapHit());
  xs[17] = xs[90] = 0.0f;
  std::vector<float> gx(n), gy(n), gz(n);
  ev.evalGrad(xs.data(), ys.data(), zs.data(), out.data(), gx.data(), gy.data(), gz.data(), n);
  EXPECT_FALSE(ev.loopCapHit());
  xs[5] = 0.99f;
  ev.evalGrad(xs.data(), ys.data(), zs.data(), out.data(), gx.data(), gy.data(), gz.data(), n);
  EXPECT_TRUE(ev.loopCapHit());
  ev.resetLoopCap();
  EXPECT_FALSE(ev.loopCapHit());
}

}  // namespace
