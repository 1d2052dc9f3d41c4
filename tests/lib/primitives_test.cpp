// Primitives (hflib.md §1) against independent transcriptions of their formulas at random
// points and parameters; the x-size sentinel; the torus zero-set hint.
#include "lib_harness.h"

namespace hfc::test {
namespace {

using V = std::vector<double>;
constexpr double kS = -1111111111111.0;

double sq(double v) { return v * v; }

// Evaluates name(x, c, reals...) at p.
double prim(const std::string& name, const V& c, const V& reals, const V& p) {
  LibCall k;
  k.x().array(c, "c");
  for (double r : reals) k.real(r);
  return valueAt(k.build(name), p);
}

TEST(LibPrimitives, QuadricsMatchFormulas) {
  Rng r;
  for (int it = 0; it < 300; ++it) {
    V c = r.vec(3, -3, 3), p = r.vec(3, -8, 8);
    double R = r.uni(0.5, 5), A = r.uni(0.5, 4), B = r.uni(0.5, 4), C = r.uni(0.5, 4);
    double X = p[0] - c[0], Y = p[1] - c[1], Z = p[2] - c[2];
    EXPECT_TRUE(near(prim("hfsphere", c, {R}, p), R * R - X * X - Y * Y - Z * Z));
    EXPECT_TRUE(near(prim("hfellipsoid", c, {A, B, C}, p), 1 - sq(X / A) - sq(Y / B) - sq(Z / C)));
    EXPECT_TRUE(near(prim("hfcylinderx", c, {R}, p), R * R - Y * Y - Z * Z));
    EXPECT_TRUE(near(prim("hfcylindery", c, {R}, p), R * R - X * X - Z * Z));
    EXPECT_TRUE(near(prim("hfcylinderz", c, {R}, p), R * R - X * X - Y * Y));
    EXPECT_TRUE(near(prim("hfellcylx", c, {A, B}, p), 1 - sq(Y / A) - sq(Z / B)));
    EXPECT_TRUE(near(prim("hfellcyly", c, {A, B}, p), 1 - sq(X / A) - sq(Z / B)));
    EXPECT_TRUE(near(prim("hfellcylz", c, {A, B}, p), 1 - sq(X / A) - sq(Y / B)));
    EXPECT_TRUE(near(prim("hfconex", c, {R}, p), X * X - sq(Y / R) - sq(Z / R)));
    EXPECT_TRUE(near(prim("hfconey", c, {R}, p), Y * Y - sq(X / R) - sq(Z / R)));
    EXPECT_TRUE(near(prim("hfconez", c, {R}, p), Z * Z - sq(X / R) - sq(Y / R)));
    EXPECT_TRUE(near(prim("hfellconex", c, {A, B}, p), X * X - sq(Y / A) - sq(Z / B)));
    EXPECT_TRUE(near(prim("hfellconey", c, {A, B}, p), Y * Y - sq(X / A) - sq(Z / B)));
    EXPECT_TRUE(near(prim("hfellconez", c, {A, B}, p), Z * Z - sq(X / A) - sq(Y / B)));
  }
}

TEST(LibPrimitives, ToriAndHint) {
  Rng r;
  for (int it = 0; it < 300; ++it) {
    V c = r.vec(3, -2, 2), p = r.vec(3, -8, 8);
    double R = r.uni(2, 5), r0 = r.uni(0.3, 1.9);
    double X = p[0] - c[0], Y = p[1] - c[1], Z = p[2] - c[2];
    double base = r0 * r0 - X * X - Y * Y - Z * Z - R * R;
    EXPECT_TRUE(near(prim("hftorusx", c, {R, r0}, p), base + 2 * R * std::sqrt(Y * Y + Z * Z)));
    EXPECT_TRUE(near(prim("hftorusy", c, {R, r0}, p), base + 2 * R * std::sqrt(X * X + Z * Z)));
    EXPECT_TRUE(near(prim("hftorusz", c, {R, r0}, p), base + 2 * R * std::sqrt(X * X + Y * Y)));
  }
  // The hint's polynomial has the value's sign (R > r0): evaluate operand b directly.
  LibCall k;
  k.x().array({0, 0, 0}, "c").real(4).real(1);
  Program& prog = k.build("hftorusz");
  const Instr& hint = prog.code[prog.result];
  ASSERT_EQ(hint.op, Op::ZeroSetHint);
  Program poly = prog;
  poly.result = hint.b;
  for (int it = 0; it < 200; ++it) {
    V p = r.vec(3, -6, 6);
    double f = valueAt(prog, p), q = valueAt(poly, p);
    if (std::fabs(f) > 1e-6) {
      EXPECT_EQ(f > 0, q > 0) << p[0] << " " << p[1] << " " << p[2];
    }
    double X = p[0], Y = p[1], Z = p[2];
    double want = -(sq(X * X + Y * Y + Z * Z + 16 - 1) - 4 * 16 * (X * X + Y * Y));
    EXPECT_TRUE(near(q, want));
  }
}

TEST(LibPrimitives, BlockAndSuperellipsoid) {
  Rng r;
  for (int it = 0; it < 300; ++it) {
    V v = r.vec(3, -3, 1), p = r.vec(3, -5, 5);
    V d = r.vec(3, 0.5, 5);
    double xt = (p[0] - v[0]) * (v[0] + d[0] - p[0]);
    double yt = (p[1] - v[1]) * (v[1] + d[1] - p[1]);
    double zt = (p[2] - v[2]) * (v[2] + d[2] - p[2]);
    double f = xt + yt - std::sqrt(xt * xt + yt * yt);
    f = f + zt - std::sqrt(f * f + zt * zt);
    EXPECT_TRUE(near(prim("hfblock", v, d, p), f));

    V c = r.vec(3, -1, 1);
    double a = r.uni(1, 3), b = r.uni(1, 3), cc = r.uni(1, 3), s1 = r.uni(0.2, 2),
           s2 = r.uni(0.2, 2);
    double X = (p[0] - c[0]) / a, Y = (p[1] - c[1]) / b, Z = (p[2] - c[2]) / cc;
    double want =
        1 - std::pow(std::pow(std::fabs(X), 2 / s2) + std::pow(std::fabs(Y), 2 / s2), s2 / s1) -
        std::pow(std::fabs(Z), 2 / s1);
    EXPECT_TRUE(near(prim("hfsuperell", c, {a, b, cc, s1, s2}, p), want));
  }
  EXPECT_EQ(prim("hfblock", {0, 0, 0}, {1, -1, 1}, {0.5, 0.5, 0.5}), kS);
  EXPECT_EQ(prim("hfellipsoid", {0, 0, 0}, {1, 0, 1}, {0.5, 0.5, 0.5}), kS);
  EXPECT_EQ(prim("hfsuperell", {0, 0, 0}, {1, 1, 1, 1, 0}, {0.5, 0.5, 0.5}), kS);
}

TEST(LibPrimitives, SentinelForWrongXSize) {
  LibCall k(2);
  k.x().array({0, 0, 0}, "c").real(1);
  EXPECT_EQ(valueAt(k.build("hfsphere"), {0.1, 0.2}), kS);
  LibCall t(4);
  t.x().array({0, 0, 0}, "c").real(3).real(1);
  EXPECT_EQ(valueAt(t.build("hftorusz"), {0, 0, 0, 0}), kS);
}

TEST(LibPrimitives, ShortCentreArrayIsACompileError) {
  LibCall k;
  k.x().array({0, 0}, "c").real(1);
  k.build("hfsphere");
  ASSERT_FALSE(k.ctx.errors.empty());
  EXPECT_NE(k.ctx.errors[0].find("'c'"), std::string::npos);
}

}  // namespace
}  // namespace hfc::test
