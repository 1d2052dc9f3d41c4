// Distance primitives: double cones, the general cylinder, distance tori and the Newton
// ellipsoid distance against independent transcriptions.
#include "lib_harness.h"

namespace hfc::test {
namespace {

using V = std::vector<double>;

// Reference Newton iteration for the ellipsoid distance (hfDEllipsoid.c's algorithm).
double dellipsoid(const V& p, const V& c, double a, double b, double cc) {
  double u = p[0] - c[0], v = p[1] - c[1], w = p[2] - c[2];
  double a2 = a * a, b2 = b * b, c2 = cc * cc;
  double au = a2 * u * u, bv = b2 * v * v, cw = c2 * w * w;
  bool inside = (u / a) * (u / a) + (v / b) * (v / b) + (w / cc) * (w / cc) < 1.0;
  double t = inside ? 0.0 : std::max(a, std::max(b, cc)) * std::sqrt(u * u + v * v + w * w);
  for (int i = 0; i < 128; ++i) {
    double P = t + a2, Q = t + b2, R = t + c2;
    double s = P * P * Q * Q * R * R - au * Q * Q * R * R - bv * P * P * R * R - cw * P * P * Q * Q;
    if (std::fabs(s) < 1e-6) break;
    double ds = 2.0 * (P * Q * R * (Q * R + P * R + P * Q) - au * Q * R * (Q + R) -
                       bv * P * R * (P + R) - cw * P * Q * (P + Q));
    t -= s / ds;
  }
  double dx = (a2 * p[0] + t * c[0]) / (t + a2) - p[0];
  double dy = (b2 * p[1] + t * c[1]) / (t + b2) - p[1];
  double dz = (c2 * p[2] + t * c[2]) / (t + c2) - p[2];
  double d = std::sqrt(dx * dx + dy * dy + dz * dz);
  return inside ? d : -d;
}

TEST(LibDistance, ConesCylinderTori) {
  Rng r;
  for (int it = 0; it < 300; ++it) {
    V c = r.vec(3, -2, 2), p = r.vec(3, -6, 6), u = r.vec(3, -1, 1);
    double R = r.uni(0.3, 3), r0 = r.uni(0.2, 1.5);
    double X = p[0] - c[0], Y = p[1] - c[1], Z = p[2] - c[2];
    double t = std::atan(R);
    EXPECT_TRUE(near(callLib("hfdconex", {c}, {R}, p),
                     -(std::sqrt(Z * Z + Y * Y) * std::cos(t) - std::fabs(X) * std::sin(t))));
    EXPECT_TRUE(near(callLib("hfdconey", {c}, {R}, p),
                     -(std::sqrt(X * X + Z * Z) * std::cos(t) - std::fabs(Y) * std::sin(t))));
    EXPECT_TRUE(near(callLib("hfdconez", {c}, {R}, p),
                     -(std::sqrt(X * X + Y * Y) * std::cos(t) - std::fabs(Z) * std::sin(t))));
    // distance from p to the line through c with direction u
    double w[3] = {X, Y, Z};
    double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    double cx = u[1] * w[2] - u[2] * w[1], cy = u[2] * w[0] - u[0] * w[2],
           cz = u[0] * w[1] - u[1] * w[0];
    EXPECT_TRUE(near(callLib("hfdcylinder", {c, u}, {R}, p),
                     R - std::sqrt((cx * cx + cy * cy + cz * cz) / uu)));
    double Rt = R + 2;
    EXPECT_TRUE(
        near(callLib("hfdtorusx", {c}, {Rt, r0}, p), -(std::hypot(std::hypot(Y, Z) - Rt, X) - r0)));
    EXPECT_TRUE(
        near(callLib("hfdtorusy", {c}, {Rt, r0}, p), -(std::hypot(std::hypot(X, Z) - Rt, Y) - r0)));
    EXPECT_TRUE(
        near(callLib("hfdtorusz", {c}, {Rt, r0}, p), -(std::hypot(std::hypot(X, Y) - Rt, Z) - r0)));
  }
}

TEST(LibDistance, EllipsoidNewton) {
  Rng r;
  for (int it = 0; it < 200; ++it) {
    V c = r.vec(3, -1, 1), p = r.vec(3, -5, 5);
    double a = r.uni(1, 3), b = r.uni(1, 3), cc = r.uni(1, 3);
    EXPECT_TRUE(
        near(callLib("hfdellipsoid", {c}, {a, b, cc}, p), dellipsoid(p, c, a, b, cc), 1e-7));
  }
  // On a sphere the distance is exact.
  EXPECT_TRUE(near(callLib("hfdellipsoid", {{0, 0, 0}}, {2, 2, 2}, {3, 0, 0}), -1.0, 1e-6));
  EXPECT_TRUE(near(callLib("hfdellipsoid", {{0, 0, 0}}, {2, 2, 2}, {0.5, 0, 0}), 1.5, 1e-6));
}

}  // namespace
}  // namespace hfc::test
