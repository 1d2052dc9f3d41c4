// hfConvArc against a transcription of hfConvArc.c (PI = 3.141592, the half-arc split
// beyond 180 degrees) and its in-place updates of angle[] and theta[].
#include "lib_harness.h"

namespace hfc::test {
namespace {

using V = std::vector<double>;
constexpr double kPi = 3.141592, kRd = kPi / 180.0;

struct Rot {
  double m[3][3];
};
Rot rot(double i, double j, double k, double c, double s) {
  double oc = 1 - c;
  return {{{c + i * i * oc, -k * s + i * j * oc, j * s + k * i * oc},
           {k * s + i * j * oc, c + j * j * oc, -i * s + j * k * oc},
           {-j * s + k * i * oc, i * s + j * k * oc, c + k * k * oc}}};
}
V applyRot(const Rot& r, const V& v) {
  V o(3);
  for (int a = 0; a < 3; ++a) o[a] = r.m[a][0] * v[0] + r.m[a][1] * v[1] + r.m[a][2] * v[2];
  return o;
}
double term(const V& q, double r, double S, double th) {
  double a = 2 * r * S * S, d2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2],
         b = 1 + r * r * S * S + S * S * d2;
  double p2 = -std::pow(r, 4) * std::pow(S, 4) +
              2 * r * r * S * S * (S * S * (d2 - 2 * q[2] * q[2]) - 1) -
              (1 + S * S * d2) * (1 + S * S * d2);
  double p1 = std::sqrt(std::fabs(p2)), p3 = p1 * p2, x = q[0], y = q[1];
  double f1 = (b * y) / (x * p2 * (a * x - b)) +
              (a * (x * x + y * y) * std::sin(th) - b * y) /
                  (x * p2 * (a * (x * std::cos(th) + y * std::sin(th)) - b));
  double w = (a * x + b) * std::tan(th / 2), f2;
  if (p2 < 0)
    f2 = 2 * b * (std::atan(-a * y / p1) + std::atan((a * y - w) / p1)) / p3;
  else
    f2 = 2 * b * (std::atanh(a * y / p1) + std::atanh((w - a * y) / p1)) / p3;
  return f1 + f2;
}
double arcRef(const V& p, const V& c, double r, double& theta, const V& axis, double& angle,
              double S, double T) {
  angle += 1e-6;
  double i = axis[0] + 1e-6, j = axis[1] + 1e-6, k = axis[2] + 1e-6,
         len = std::sqrt(i * i + j * j + k * k);
  if (len < 1e-6) len = 1e-6;
  Rot R = rot(i / len, j / len, k / len, std::cos(kRd * -angle), std::sin(kRd * -angle));
  V d = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
  double f = 0;
  if (theta > 360) theta = 360;
  if (theta > 180) {
    double over = (theta - 180) * kRd;
    theta = 180;
    f +=
        term(applyRot(rot(0, 0, 1, std::cos(kRd * -180.0), std::sin(kRd * -180.0)), applyRot(R, d)),
             r, S, over);
  }
  f += term(applyRot(R, d), r, S, theta * kRd);
  return f - T;
}

TEST(LibConvArc, MatchesTranscriptionAndMutatesArrays) {
  Rng rng;
  int compared = 0;
  for (int it = 0; it < 300; ++it) {
    V p = rng.vec(3, -3, 3), c = rng.vec(3, -1, 1), axis = rng.vec(3, -1, 1);
    double r = rng.uni(0.5, 2), S = rng.uni(0.5, 1.5), T = 0.1;
    double theta = it % 3 == 0 ? rng.uni(190, 400) : rng.uni(20, 170), angle = rng.uni(-90, 90);
    double thRef = theta, angRef = angle;
    double want = arcRef(p, c, r, thRef, axis, angRef, S, T);
    LibCall k;
    k.x()
        .array(c, "center")
        .array({r}, "radius")
        .array({theta}, "theta")
        .array(axis, "axis")
        .array({angle}, "angle");
    k.array({S}, "S").real(T);
    Program& prog = k.build("hfconvarc");
    PointResult res = evalAt(prog, p);
    if (!std::isfinite(want)) continue;
    ASSERT_EQ(res.status, EvalStatus::Ok) << res.error;
    EXPECT_TRUE(near(res.value, want, 1e-8)) << it;
    ++compared;
    int thetaSlot = k.arrays[3], angleSlot = k.arrays[5];
    k.resultSlot(thetaSlot);
    EXPECT_DOUBLE_EQ(valueAt(k.p, p), thRef);
    k.resultSlot(angleSlot);
    EXPECT_DOUBLE_EQ(valueAt(k.p, p), angRef);
  }
  EXPECT_GT(compared, 250);
}

}  // namespace
}  // namespace hfc::test
