// The Virtual Shikki model (assets/models/shikki.hf) computes the function of
// benchmark-models.md §2: compiled with hfc and evaluated by the strict point evaluator, it
// matches an independent C++ transcription at thousands of points of its bounding box.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"
#include "shikki_reference.h"

namespace {

std::string model(const char* name) { return std::string(FREP_MODELS_DIR) + "/" + name; }

TEST(ShikkiModel, MatchesIndependentTranscription) {
  hfc::CompiledModel m = hfc::compileFile(model("shikki.hf"));
  ASSERT_TRUE(m.ok) << (m.diagnostics.empty() ? "" : hfc::formatDiagnostic(m.diagnostics[0]));
  EXPECT_EQ(m.program.sDim, 3);
  hfc::PointEvaluator ev(m.program);
  std::mt19937_64 g(2026);
  std::uniform_real_distribution<double> ux(-21, 21), uy(-5, 19), uz(-13, 13);
  int inside = 0, compared = 0;
  std::vector<double> a(1, 0.0);
  for (int i = 0; i < 4000; ++i) {
    double x = ux(g), y = uy(g), z = uz(g);
    double want = frep_test::shikki::scene(x, y, z);
    std::vector<double> p = {x, y, z};
    hfc::PointResult r = ev.eval(p, a);
    ASSERT_EQ(r.status, hfc::EvalStatus::Ok) << r.error << " at " << x << "," << y << "," << z;
    double tol = 1e-9 * std::max(1.0, std::fabs(want));
    EXPECT_NEAR(r.value, want, tol) << "at " << x << "," << y << "," << z;
    ++compared;
    if (want >= 0) ++inside;
    ASSERT_EQ(r.attrs.size(), 3u);
    for (double c : r.attrs) {
      EXPECT_GE(c, 0.0);
      EXPECT_LE(c, 1.0);
    }
  }
  EXPECT_EQ(compared, 4000);
  EXPECT_GT(inside, 40);  // the pieces occupy a visible share of the box
}

// The colour of each piece where a ray first meets the surface: red lacquer outside,
// black in the cup bowl and on the table, a gold band on the pot and the cup's rim.
TEST(ShikkiModel, ColoursOnTheSurface) {
  hfc::CompiledModel m = hfc::compileFile(model("shikki.hf"));
  ASSERT_TRUE(m.ok);
  hfc::PointEvaluator ev(m.program);
  std::vector<double> a(1, 0.0);
  auto f = [&](double t, const double* o, const double* d) {
    std::vector<double> p = {o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]};
    return ev.eval(p, a);
  };
  // March to the first sign change, bisect, return the colour just inside.
  auto hitColour = [&](std::vector<double> o, std::vector<double> d) {
    double t0 = 0, step = 0.01;
    while (f(t0 + step, o.data(), d.data()).value < 0 && t0 < 60) t0 += step;
    double lo = t0, hi = t0 + step;
    for (int i = 0; i < 60; ++i) {
      double mid = 0.5 * (lo + hi);
      (f(mid, o.data(), d.data()).value < 0 ? lo : hi) = mid;
    }
    return f(hi, o.data(), d.data()).attrs;
  };
  const std::vector<double> red = {0.55, 0.06, 0.04}, black = {0.04, 0.03, 0.03},
                            gold = {0.83, 0.65, 0.22};
  auto expectColour = [](const std::vector<double>& got, const std::vector<double>& want,
                         const char* what) {
    ASSERT_EQ(got.size(), 3u) << what;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], 1e-9) << what;
  };
  expectColour(hitColour({-21, 2, 0}, {1, 0, 0}), red, "stand, outer wall");
  expectColour(hitColour({0, 5, -9}, {0, -1, 0}), black, "table, tray floor");
  expectColour(hitColour({-9, 25, -1.1}, {0, -1, 0}), black, "cup, inside the bowl");
  expectColour(hitColour({-9, 16.8, -13}, {0, 0, 1}), gold, "cup, rim band");
  expectColour(hitColour({11, 4, -13}, {0, 0, 1}), gold, "sake pot, band");
  expectColour(hitColour({11, 2, -13}, {0, 0, 1}), red, "sake pot, body below the band");
}

}  // namespace
