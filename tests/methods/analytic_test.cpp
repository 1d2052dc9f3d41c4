// The analytic method on hand-built IR: recognition of CSG trees of polynomial leaves (with
// the refusal message naming the first non-polynomial part) and exact ray hits.
#include <gtest/gtest.h>

#include <cmath>

#include "hfc/ir/ir.h"
#include "hfc/methods/analytic.h"

namespace {

using hfc::Builder;
using hfc::Op;
using hfc::Program;
using hfc::ValueId;

// R^2 - (x-cx)^2 - y^2 - z^2
ValueId sphere(Builder& b, double cx, double r) {
  ValueId x = b.sub(b.input(0), b.constant(cx));
  ValueId s = b.add(b.add(b.sq(x), b.sq(b.input(1))), b.sq(b.input(2)));
  return b.sub(b.constant(r * r), s);
}

TEST(Analytic, SphereDepthMatchesClosedForm) {
  Program p;
  Builder b(p);
  p.result = sphere(b, 0.0, 5.0);
  auto rec = hfc::recogniseAnalytic(p, {});
  ASSERT_TRUE(rec.model) << rec.reason;
  EXPECT_EQ(rec.model->maxDegree, 2);
  for (double oy : {0.0, 1.0, 3.0, 4.9}) {
    double o[3] = {0, oy, 20}, d[3] = {0, 0, -1};
    auto h = hfc::analyticIntersect<double>(*rec.model, o, d, 0.0, 100.0);
    ASSERT_TRUE(h.hit);
    double want = 20.0 - std::sqrt(25.0 - oy * oy);
    EXPECT_NEAR(h.t, want, 1e-6 * want);
  }
  double o[3] = {0, 5.1, 20}, d[3] = {0, 0, -1};
  EXPECT_FALSE((hfc::analyticIntersect<double>(*rec.model, o, d, 0.0, 100.0).hit));
}

TEST(Analytic, CsgDifferenceAndExit) {
  // big sphere minus small sphere shifted: ray along x through both
  Program p;
  Builder b(p);
  p.result = b.binary(Op::RSub, sphere(b, 0.0, 5.0), sphere(b, 4.0, 2.0));
  auto rec = hfc::recogniseAnalytic(p, {});
  ASSERT_TRUE(rec.model) << rec.reason;
  double o[3] = {20, 0, 0}, d[3] = {-1, 0, 0};
  auto h = hfc::analyticIntersect<double>(*rec.model, o, d, 0.0, 100.0);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t, 20.0 - 2.0, 1e-9);  // the small sphere's far side at x = 2
  // from inside at x = 0, seek the exit going -x: x = -5
  double o2[3] = {0, 0, 0}, d2[3] = {-1, 0, 0};
  auto e = hfc::analyticIntersect<double>(*rec.model, o2, d2, 0.0, 100.0, true);
  ASSERT_TRUE(e.hit);
  EXPECT_NEAR(e.t, 5.0, 1e-9);
}

TEST(Analytic, TorusThroughZeroSetHint) {
  // value: sqrt-based torus; hint: quartic with the same zero set (R = 4, r0 = 1, axis z)
  Program p;
  Builder b(p);
  ValueId x = b.input(0), y = b.input(1), z = b.input(2);
  ValueId rho2 = b.add(b.sq(x), b.sq(y));
  ValueId all = b.add(rho2, b.sq(z));
  ValueId value = b.add(b.sub(b.sub(b.constant(1.0), all), b.constant(16.0)),
                        b.mul(b.constant(8.0), b.unary(Op::Sqrt, rho2)));
  ValueId k = b.add(all, b.constant(16.0 - 1.0));
  ValueId quartic = b.neg(b.sub(b.sq(k), b.mul(b.constant(64.0), rho2)));
  p.result = b.zeroSetHint(value, quartic);
  auto rec = hfc::recogniseAnalytic(p, {});
  ASSERT_TRUE(rec.model) << rec.reason;
  EXPECT_EQ(rec.model->maxDegree, 4);
  double o[3] = {-20, 0, 0}, d[3] = {1, 0, 0};
  auto h = hfc::analyticIntersect<double>(*rec.model, o, d, 0.0, 100.0);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t, 15.0, 1e-6 * 15);  // x = -5
  // grazing ray tangent to the tube top (z = 1): float must still find (or cleanly miss) it
  float of[3] = {-20, 0, 0.999f}, df[3] = {1, 0, 0};
  // Leaves within Horner's rounding bound read as 0 (docs/ray_methods.md), so float may miss
  // this chord; a hit must be at the right place.
  auto hf = hfc::analyticIntersect<float>(*rec.model, of, df, 0.0f, 100.0f);
  double want = 20.0 - (4.0 + std::sqrt(1.0 - 0.999 * 0.999));
  if (hf.hit) {
    EXPECT_NEAR(hf.t, want, 1e-3 * want);
  }
}

TEST(Analytic, RefusalNamesFirstNonPolynomialPart) {
  Program p;
  Builder b(p);
  b.setLoc({3, 14});
  ValueId s = b.unary(Op::Sin, b.input(0));
  b.setLoc({4, 2});
  p.result = b.binary(Op::ROr, sphere(b, 0, 1), s);
  auto rec = hfc::recogniseAnalytic(p, {});
  EXPECT_FALSE(rec.model);
  EXPECT_NE(rec.reason.find("sin"), std::string::npos) << rec.reason;
  EXPECT_NE(rec.reason.find("3:14"), std::string::npos) << rec.reason;
}

TEST(Analytic, DegreeAboveFourRefused) {
  Program p;
  Builder b(p);
  ValueId x2 = b.sq(b.input(0));
  p.result = b.mul(b.mul(x2, x2), b.input(0));  // x^5
  auto rec = hfc::recogniseAnalytic(p, {});
  EXPECT_FALSE(rec.model);
  EXPECT_NE(rec.reason.find("degree"), std::string::npos) << rec.reason;
}

TEST(Analytic, ParametersEnterTheCoefficients) {
  Program p;
  Builder b(p);
  ValueId r = b.param(0);
  ValueId s = b.add(b.add(b.sq(b.input(0)), b.sq(b.input(1))), b.sq(b.input(2)));
  p.result = b.sub(b.mul(r, r), s);
  std::vector<double> params{3.0};
  auto rec = hfc::recogniseAnalytic(p, params);
  ASSERT_TRUE(rec.model) << rec.reason;
  double o[3] = {0, 0, 10}, d[3] = {0, 0, -1};
  auto h = hfc::analyticIntersect<double>(*rec.model, o, d, 0.0, 100.0);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t, 7.0, 1e-12);
}

}  // namespace
