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

// Points on each piece: colours are the documented lacquer colours.
TEST(ShikkiModel, ColoursPerPiece) {
  hfc::CompiledModel m = hfc::compileFile(model("shikki.hf"));
  ASSERT_TRUE(m.ok);
  hfc::PointEvaluator ev(m.program);
  std::vector<double> a(1, 0.0);
  auto colourAt = [&](double x, double y, double z) {
    std::vector<double> p = {x, y, z};
    return ev.eval(p, a).attrs;
  };
  std::vector<double> tableTop = colourAt(0, -0.2, 0);  // inside the table top
  EXPECT_LT(tableTop[0], 0.1);                          // black
  std::vector<double> stand = colourAt(-9, 8, 0);       // the stand's block
  EXPECT_GT(stand[0], 0.5);                             // red
  EXPECT_LT(stand[1], 0.1);
}

}  // namespace
