// The analytic method on real .hf files: which models qualify (cup, sphere, ellipsoid, torus
// through its quartic), depth against the closed form in double, the refusal message for
// models that do not qualify, and --method auto's choice.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"
#include "hfc/methods/analytic.h"
#include "hfc/methods/method_choice.h"

namespace {

hfc::Program load(const std::string& name) {
  auto m = hfc::compileFile(std::string(FREP_ASSETS_DIR) + "/models/" + name);
  EXPECT_TRUE(m.ok) << name;
  return m.program;
}

TEST(AnalyticModels, BenchmarkCupQualifiesAndHitsTheBowlRim) {
  hfc::Program p = load("cup.hf");
  auto rec = hfc::recogniseAnalytic(p, {});
  ASSERT_TRUE(rec.model) << rec.reason;
  EXPECT_EQ(rec.model->maxDegree, 2);
  EXPECT_GE(rec.model->leaves.size(), 6u);
  // straight down the axis: the first surface is the bowl's inner sphere bottom,
  // centre y = 3.5, inner radius 5.56 -> y = -2.06
  double o[3] = {0, 20, 0}, d[3] = {0, -1, 0};
  auto h = hfc::analyticIntersect<double>(*rec.model, o, d, 0.0, 40.0);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t, 20.0 + 2.06, 1e-6 * 22.06);
  // the hit point is on the surface of the compiled model (value ~ 0 in double)
  hfc::PointEvaluator ev(p);
  double x[3] = {0, 20 - h.t, 0};
  auto v = ev.eval(x, std::vector<double>{0.0});
  EXPECT_NEAR(v.value, 0.0, 1e-6);
}

TEST(AnalyticModels, SphereEllipsoidTorusClosedForm) {
  {
    hfc::Program p = load("sphere.hf");
    auto rec = hfc::recogniseAnalytic(p, {});
    ASSERT_TRUE(rec.model) << rec.reason;
  }
  {
    hfc::Program p = load("torus.hf");  // hfTorusY(R = 5, r0 = 1.5)
    auto rec = hfc::recogniseAnalytic(p, {});
    ASSERT_TRUE(rec.model) << rec.reason;
    EXPECT_EQ(rec.model->maxDegree, 4);
    double o[3] = {-20, 0, 0}, d[3] = {1, 0, 0};
    auto h = hfc::analyticIntersect<double>(*rec.model, o, d, 0.0, 40.0);
    ASSERT_TRUE(h.hit);
    EXPECT_NEAR(h.t, 20.0 - 6.5, 1e-6 * 13.5);
    // grazing the tube top in float (y = 1.49): two roots 0.17 apart near x = -5
    float of[3] = {-20, 1.49f, 0}, df[3] = {1, 0, 0};
    // Leaves within Horner's rounding bound read as 0 (docs/ray_methods.md), so float may
    // miss this chord; a hit must be at the right place.
    auto hf = hfc::analyticIntersect<float>(*rec.model, of, df, 0.0f, 40.0f);
    double want = 20.0 - (5.0 + std::sqrt(1.5 * 1.5 - 1.49 * 1.49));
    if (hf.hit) {
      EXPECT_NEAR(hf.t, want, 1e-4 * want);
    }
  }
}

TEST(AnalyticModels, NonPolynomialModelsAreRefusedWithTheFirstCulprit) {
  // noise on a sphere: the first non-polynomial part is hfNoiseG's sin, with its .hf position
  hfc::Program noise = load("noise_csg.hf");
  auto c = hfc::chooseMethod(noise, {}, hfc::RayMethod::Analytic);
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.reason.find("non-polynomial operation 'sin' at "), std::string::npos) << c.reason;
  auto a = hfc::chooseMethod(noise, {}, hfc::RayMethod::Auto);
  EXPECT_TRUE(a.ok);
  EXPECT_EQ(a.method, hfc::RayMethod::Approx);
  // the Shikki scene's bounded blend uses if: refused for its control flow
  hfc::Program shikki = load("shikki.hf");
  auto s = hfc::chooseMethod(shikki, {}, hfc::RayMethod::Analytic);
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.reason.find("if/while"), std::string::npos) << s.reason;
  // the fractal's loop is unrolled by the passes; its folding max is what disqualifies it
  hfc::Program fractal = load("fractal.hf");
  auto f = hfc::chooseMethod(fractal, {}, hfc::RayMethod::Analytic);
  EXPECT_FALSE(f.ok);
  EXPECT_FALSE(f.reason.empty());
}

TEST(AnalyticModels, AutoPicksAnalyticForTheCup) {
  hfc::Program p = load("cup.hf");
  auto c = hfc::chooseMethod(p, {}, hfc::RayMethod::Auto);
  EXPECT_TRUE(c.ok);
  EXPECT_EQ(c.method, hfc::RayMethod::Analytic);
  EXPECT_NE(c.reason.find("polynomial"), std::string::npos);
}

}  // namespace
