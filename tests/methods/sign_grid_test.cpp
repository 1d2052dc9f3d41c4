// The sign grid on the benchmark models (their scene boxes and parameters): every cell it
// gives a sign really has that sign at random points (double point evaluator and float batch
// evaluator), it proves enough cells to matter, and the DDA spans and sample ranges cover
// every sample that lies in a cell the search may not skip; the packet walk gives the same
// spans as the scalar walk.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "hfc/batch/batch_evaluator.h"
#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"
#include "hfc/methods/sign_grid.h"
#include "hfc/methods/span_walk.h"
#include "render/scene_file.h"

namespace {

struct ModelCase {
  const char* name;
  double minProvenShare;  // cells with a proven sign, at least (what makes the grid pay)
};

class SignGridModels : public ::testing::TestWithParam<ModelCase> {
 protected:
  void SetUp() override {
    const std::string assets = FREP_ASSETS_DIR;
    auto m = hfc::compileFile(assets + "/models/" + GetParam().name + ".hf");
    ASSERT_TRUE(m.ok);
    program_ = m.program;
    scene_ = frep::loadSceneFile(assets + "/scenes/" + GetParam().name + ".scene");
    params_ = scene_.params;
    params_.resize(std::max(program_.aDim, 1), 0.0);
    const double lo[3] = {scene_.boxMin[0], scene_.boxMin[1], scene_.boxMin[2]};
    const double hi[3] = {scene_.boxMax[0], scene_.boxMax[1], scene_.boxMax[2]};
    hfc::SignGridOptions opt;
    opt.resolution = 32;
    grid_ = hfc::SignGrid::build(program_, params_, lo, hi, opt);
    const auto& st = grid_.stats();
    std::printf("%s: %dx%dx%d cells, %.1f%% outside, %.1f%% inside, %ld interval evaluations\n",
                GetParam().name, grid_.dims()[0], grid_.dims()[1], grid_.dims()[2],
                100.0 * st.outside / st.cells, 100.0 * st.inside / st.cells, st.evaluations);
  }
  // The cell of a point, as the grid's walk computes it.
  void cellOf(const float p[3], int c[3]) const {
    for (int a = 0; a < 3; ++a) {
      const float lo = static_cast<float>(scene_.boxMin[a]);
      const float size =
          static_cast<float>((scene_.boxMax[a] - scene_.boxMin[a]) / grid_.dims()[a]);
      c[a] = std::clamp(static_cast<int>(std::floor((p[a] - lo) / size)), 0, grid_.dims()[a] - 1);
    }
  }

  hfc::Program program_;
  frep::Scene scene_;
  std::vector<double> params_;
  hfc::SignGrid grid_;
};

TEST_P(SignGridModels, ProvenSignsHoldAtRandomPoints) {
  ASSERT_FALSE(grid_.empty());
  const auto& st = grid_.stats();
  EXPECT_GE(static_cast<double>(st.outside + st.inside) / st.cells, GetParam().minProvenShare);
  hfc::PointEvaluator point(program_);
  hfc::BatchEvaluator batch(program_);
  batch.setParams(std::vector<float>(params_.begin(), params_.end()));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  constexpr int kPoints = 4096;
  std::vector<float> xs, ys, zs, f(kPoints);
  std::vector<int> want;
  int checked = 0;
  for (int i = 0; i < kPoints; ++i) {
    double x[3];
    for (int a = 0; a < 3; ++a)
      x[a] = scene_.boxMin[a] + u(rng) * (scene_.boxMax[a] - scene_.boxMin[a]);
    const float xf[3] = {static_cast<float>(x[0]), static_cast<float>(x[1]),
                         static_cast<float>(x[2])};
    int c[3];
    cellOf(xf, c);
    const hfc::CellSign s = grid_.at(c[0], c[1], c[2]);
    if (s == hfc::CellSign::Unknown) continue;
    const double xd[3] = {xf[0], xf[1], xf[2]};
    auto r = point.eval(xd, params_);
    if (r.status != hfc::EvalStatus::Ok) continue;
    ++checked;
    EXPECT_EQ(r.value >= 0, s == hfc::CellSign::Inside)
        << "f(" << xd[0] << ", " << xd[1] << ", " << xd[2] << ") = " << r.value;
    xs.push_back(xf[0]), ys.push_back(xf[1]), zs.push_back(xf[2]);
    want.push_back(s == hfc::CellSign::Inside);
  }
  batch.eval(xs.data(), ys.data(), zs.data(), f.data(), static_cast<int>(xs.size()));
  for (size_t i = 0; i < xs.size(); ++i)
    EXPECT_EQ(f[i] >= 0, want[i] == 1)
        << "float f(" << xs[i] << ", " << ys[i] << ", " << zs[i] << ") = " << f[i];
  EXPECT_GT(checked, 200);
}

TEST_P(SignGridModels, SpansAndRangesCoverEveryUnskippableSample) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const float step = 0.05f;
  for (int ray = 0; ray < 300; ++ray) {
    // a ray from a point on a sphere around the box through a random point inside it
    float target[3], o[3], d[3];
    for (int a = 0; a < 3; ++a)
      target[a] =
          static_cast<float>(scene_.boxMin[a] + u(rng) * (scene_.boxMax[a] - scene_.boxMin[a]));
    float len = 0;
    for (int a = 0; a < 3; ++a) d[a] = u(rng) - 0.5f, len += d[a] * d[a];
    len = std::sqrt(len);
    for (int a = 0; a < 3; ++a) d[a] /= len, o[a] = target[a] - 40.0f * d[a];
    // clip to the box
    float t0 = 0, t1 = 1e9f;
    for (int a = 0; a < 3; ++a) {
      const float ta = (static_cast<float>(scene_.boxMin[a]) - o[a]) / d[a];
      const float tb = (static_cast<float>(scene_.boxMax[a]) - o[a]) / d[a];
      t0 = std::max(t0, std::min(ta, tb)), t1 = std::min(t1, std::max(ta, tb));
    }
    ASSERT_LE(t0, t1);
    for (hfc::CellSign skip : {hfc::CellSign::Outside, hfc::CellSign::Inside}) {
      float spans[2 * 64];
      const int ns = grid_.searchSpans(o, d, t0, t1, skip, spans, 64);
      const int last = static_cast<int>(std::ceil((t1 - t0) / step));
      int ranges[2 * 32];
      const int nr = hfc::searchRanges(grid_, o, d, t0, t1, step, last, skip, ranges, 32);
      for (int s = 1; s < ns; ++s) EXPECT_LE(spans[2 * s - 1], spans[2 * s]);
      // Up to the first sample in a cell of the sign the search looks for (where it surely
      // stops), every sample not in a `skip` cell must be covered.
      const auto target = static_cast<hfc::CellSign>(-static_cast<int>(skip));
      for (int k = 0; k <= last; ++k) {
        const float t = std::min(t0 + static_cast<float>(k) * step, t1);
        const float p[3] = {o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]};
        int c[3];
        cellOf(p, c);
        const hfc::CellSign cs = grid_.at(c[0], c[1], c[2]);
        if (cs == skip) continue;
        bool inSpan = false, inRange = false;
        for (int s = 0; s < ns; ++s)
          inSpan |= t >= spans[2 * s] - 1e-3f && t <= spans[2 * s + 1] + 1e-3f;
        for (int r = 0; r < nr; ++r) inRange |= k >= ranges[2 * r] && k <= ranges[2 * r + 1];
        std::string sp;
        for (int q = 0; q < ns; ++q)
          sp += " [" + std::to_string(spans[2 * q]) + ", " + std::to_string(spans[2 * q + 1]) + "]";
        EXPECT_TRUE(inSpan) << "ray " << ray << " sample " << k << " t = " << t
                            << " in a cell of sign " << static_cast<int>(cs) << ", skipping "
                            << static_cast<int>(skip) << "; t0 = " << t0 << ", t1 = " << t1
                            << ", spans" << sp;
        EXPECT_TRUE(inRange) << "ray " << ray << " sample " << k;
        // the neighbours a bracket needs are there too
        if (k > 0) {
          bool prev = false;
          for (int r = 0; r < nr; ++r) prev |= k - 1 >= ranges[2 * r] && k - 1 <= ranges[2 * r + 1];
          EXPECT_TRUE(prev) << "ray " << ray << " sample " << k - 1;
        }
        if (cs == target) break;
      }
    }
  }
}

// The packet walk (SpanWalker, every instruction-set variant this processor has) gives the
// scalar walk's two spans bit for bit, for rays from outside the box and for rays that start
// inside it (as secondary rays do), in packets of 1 to 16 lanes, with and without stopLength.
TEST_P(SignGridModels, PacketWalkGivesTheScalarWalksSpans) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  int variants = 0;
  for (const char* isa : {"avx512", "avx2", "generic"}) {
    setenv("FREP_WALK_ISA", isa, 1);
    for (hfc::CellSign skip : {hfc::CellSign::Outside, hfc::CellSign::Inside}) {
      hfc::SpanWalker walker(grid_, skip);
      if (std::string(walker.isa()) != isa) continue;  // not on this processor
      ++variants;
      for (int packet = 0; packet < 60; ++packet) {
        const int n = 1 + packet % 16;
        const float stopLength = packet % 3 == 0 ? 0.15f : 0.0f;
        float ox[16], oy[16], oz[16], dx[16], dy[16], dz[16], t0[16], t1[16];
        for (int i = 0; i < n; ++i) {
          float o[3], d[3], len = 0;
          for (int a = 0; a < 3; ++a) {
            const float lo = static_cast<float>(scene_.boxMin[a]),
                        hi = static_cast<float>(scene_.boxMax[a]);
            o[a] = lo + (u(rng) * 1.4f - 0.2f) * (hi - lo);  // inside the box or a little outside
            d[a] = u(rng) - 0.5f, len += d[a] * d[a];
          }
          if (i % 5 == 0)
            d[i % 3] = 0, len = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];  // axis-parallel
          len = std::sqrt(len);
          ox[i] = o[0], oy[i] = o[1], oz[i] = o[2];
          dx[i] = d[0] / len, dy[i] = d[1] / len, dz[i] = d[2] / len;
          t0[i] = u(rng) * 2.0f, t1[i] = t0[i] + u(rng) * 30.0f;
          if (i == 7) t1[i] = t0[i] - 1.0f;  // an empty range
        }
        const hfc::SpanWalker::Rays rays{n, ox, oy, oz, dx, dy, dz, t0, t1};
        float spans[16][4];
        int nSpans[16];
        walker.walk(rays, spans, nSpans, stopLength);
        for (int i = 0; i < n; ++i) {
          const float o[3] = {ox[i], oy[i], oz[i]}, d[3] = {dx[i], dy[i], dz[i]};
          float want[4];
          const int nw = grid_.searchSpans(o, d, t0[i], t1[i], skip, want, 2, stopLength);
          ASSERT_EQ(nSpans[i], nw) << isa << " packet " << packet << " lane " << i;
          for (int q = 0; q < 2 * nw; ++q)
            ASSERT_EQ(spans[i][q], want[q]) << isa << " packet " << packet << " lane " << i;
        }
      }
    }
  }
  unsetenv("FREP_WALK_ISA");
  EXPECT_GE(variants, 2);  // the generic loop and at least one vector variant, both skips
}

// The branch-free cell coordinate is floor(x) clamped to [0, n - 1] for every float, NaN
// and infinities included (they go to an edge cell).
TEST(SignGridCells, CellCoordIsTheClampedFloor) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-80.0f, 80.0f);
  std::vector<float> xs = {-1e30f, -2.5f, -1.0f, -0.5f, -0.0f, 0.0f,  1e-7f,    0.999999f,
                           1.0f,   31.0f, 31.5f, 32.0f, 33.0f, 1e30f, INFINITY, -INFINITY};
  for (int i = 0; i < 20000; ++i) xs.push_back(u(rng));
  for (int n : {1, 7, 32, 96}) {
    for (float x : xs) {
      const float q = std::floor(x);
      const int want = q < 0 ? 0 : (q >= static_cast<float>(n) ? n - 1 : static_cast<int>(q));
      ASSERT_EQ(hfc::SignGrid::cellCoord(x, n), want) << "x = " << x << ", n = " << n;
    }
    EXPECT_EQ(hfc::SignGrid::cellCoord(NAN, n), 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Benchmark, SignGridModels,
                         ::testing::Values(ModelCase{"cup", 0.7}, ModelCase{"metamorphosis", 0.5},
                                           ModelCase{"noise_csg", 0.3}, ModelCase{"shikki", 0.4},
                                           ModelCase{"sphere", 0.8}, ModelCase{"torus", 0.15}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(SignGrid, ResolutionZeroGivesNoGridAndABudgetACoarserOne) {
  auto m = hfc::compileFile(std::string(FREP_ASSETS_DIR) + "/models/sphere.hf");
  ASSERT_TRUE(m.ok);
  const double lo[3] = {-4.5, -4.5, -4.5}, hi[3] = {4.5, 4.5, 4.5};
  hfc::SignGridOptions off;
  off.resolution = 0;
  EXPECT_TRUE(hfc::SignGrid::build(m.program, {}, lo, hi, off).empty());
  // A budget of one level: the whole box is one undecided block, and a ray searches it all.
  hfc::SignGridOptions tiny;
  tiny.maxEvaluations = 1;
  hfc::SignGrid g = hfc::SignGrid::build(m.program, {}, lo, hi, tiny);
  ASSERT_FALSE(g.empty());
  EXPECT_TRUE(g.stats().coarse);
  EXPECT_EQ(g.stats().outside + g.stats().inside, 0);
  const float o[3] = {-10, 0, 0}, d[3] = {1, 0, 0};
  float spans[4];
  ASSERT_EQ(g.searchSpans(o, d, 5.5f, 14.5f, hfc::CellSign::Outside, spans, 2), 1);
  EXPECT_EQ(spans[0], 5.5f);
  EXPECT_EQ(spans[1], 14.5f);
  // A little more budget: a coarser grid than asked for, still sound, some cells proven.
  hfc::SignGridOptions some;
  some.maxEvaluations = 600;
  hfc::SignGrid c = hfc::SignGrid::build(m.program, {}, lo, hi, some);
  EXPECT_TRUE(c.stats().coarse);
  EXPECT_GT(c.stats().outside, 0);
  EXPECT_LT(c.stats().evaluations, 600);
}

}  // namespace
