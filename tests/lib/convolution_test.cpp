// Cauchy convolution surfaces (points, segments, polylines, the radius form) against
// transcriptions of hflib.md; the zero-length segment is a compile error when constant.
#include "lib_harness.h"

namespace hfc::test {
namespace {

using V = std::vector<double>;

double lineTerm(const V& p, const double* b, const double* e, double S) {
  double ex = e[0] - b[0], ey = e[1] - b[1], ez = e[2] - b[2];
  double l = std::sqrt(ex * ex + ey * ey + ez * ez);
  double dx = p[0] - b[0], dy = p[1] - b[1], dz = p[2] - b[2];
  double xx = (dx * ex + dy * ey + dz * ez) / l;
  double dd = dx * dx + dy * dy + dz * dz;
  double p2 = 1 + S * S * (dd - xx * xx), q2 = 1 + S * S * (dd + l * l - 2 * l * xx);
  double pp = std::sqrt(p2);
  return xx / (2 * p2 * (p2 + S * S * xx * xx)) + (l - xx) / (2 * p2 * q2) +
         (std::atan(S * xx / pp) + std::atan(S * (l - xx) / pp)) / (2 * S * p2 * pp);
}

TEST(LibConvolution, PointsLinesCurves) {
  Rng r;
  for (int it = 0; it < 200; ++it) {
    int n = 1 + it % 3;
    V pts = r.vec(3 * (n + 1), -3, 3), ends = r.vec(3 * n, -3, 3), S = r.vec(n, 0.5, 2),
      p = r.vec(3, -4, 4);
    double T = r.uni(0, 0.5);
    double fp = 0, fl = 0, fc = 0;
    for (int i = 0; i < n; ++i) {
      double dx = p[0] - pts[3 * i], dy = p[1] - pts[3 * i + 1], dz = p[2] - pts[3 * i + 2];
      double den = 1 + S[i] * S[i] * (dx * dx + dy * dy + dz * dz);
      fp += 1 / (den * den);
      fl += lineTerm(p, &pts[3 * i], &ends[3 * i], S[i]);
      fc += lineTerm(p, &pts[3 * i], &pts[3 * i + 3], S[i]);
    }
    V firstPts(pts.begin(), pts.begin() + 3 * n);
    EXPECT_TRUE(near(callLib("hfconvpoint", {firstPts, S}, {T}, p), fp - T));
    EXPECT_TRUE(near(callLib("hfconvline", {firstPts, ends, S}, {T}, p), fl - T));
    EXPECT_TRUE(near(callLib("hfconvcurve", {pts, S}, {T}, p), fc - T));
  }
}

TEST(LibConvolution, LineR) {
  Rng r;
  for (int it = 0; it < 200; ++it) {
    int n = 1 + it % 3;
    V bg = r.vec(3 * n, -3, 3), en = r.vec(3 * n, -3, 3), p = r.vec(3, -4, 4);
    double R = r.uni(0.3, 2), S = R >= 1 ? 1 : 1 / R, f = 0, T = 0;
    for (int i = 0; i < n; ++i) {
      double ex = en[3 * i] - bg[3 * i], ey = en[3 * i + 1] - bg[3 * i + 1],
             ez = en[3 * i + 2] - bg[3 * i + 2];
      double l = std::sqrt(ex * ex + ey * ey + ez * ez);
      double pT2 = 1 + S * S * R * R, qT2 = 1 + S * S * (R * R + l * l), pT = std::sqrt(pT2);
      T = l / (2 * pT2 * qT2) + std::atan(S * l / pT) / (2 * S * pT2 * pT);
      double t = lineTerm(p, &bg[3 * i], &en[3 * i], S);
      if (f < 1) {
        f += t;
        if (f > 1) f = 1;
      }
    }
    EXPECT_TRUE(near(callLib("hfconvliner", {bg, en}, {R}, p), f - T));
  }
}

TEST(LibConvolution, ZeroLengthSegment) {
  LibCall k;
  k.x().array({1, 2, 3}, "b").array({1, 2, 3}, "e").array({1}, "S").real(0.1);
  Program& prog = k.build("hfconvline");
  ASSERT_EQ(k.ctx.errors.size(), 1u);
  EXPECT_NE(k.ctx.errors[0].find("same coordinate"), std::string::npos);
  // A zero-length segment known only at run time: the strict division reports it.
  LibCall rt;
  rt.x().array({0, 0, 0}, "b");
  int e = rt.b.newArray("e", 3);
  for (int i = 0; i < 3; ++i) rt.b.store(e + i, rt.b.param(0));
  rt.arrayAt(e, 3, "e").array({1}, "S").real(0.1);
  PointResult r = evalAt(rt.build("hfconvline"), {1, 1, 1});
  EXPECT_TRUE(rt.ctx.errors.empty());
  EXPECT_EQ(r.status, EvalStatus::DomainError);
  (void)prog;
}

}  // namespace
}  // namespace hfc::test
