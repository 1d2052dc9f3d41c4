// Attribute functions: conditional writes into s (hfA_SetColor, hfA_SetAttributes,
// hfA_Union), interpolation (hfA_Lerp/hfA_Cerp), and the scalar helpers.
#include "lib_harness.h"

namespace hfc::test {
namespace {

using V = std::vector<double>;

TEST(LibAttributes, SetColorWritesOnlyInside) {
  for (double f : {-0.5, 0.0, 0.7}) {
    LibCall k(3, 3);
    k.real(f).s().real(0.1).real(0.2).real(0.3);
    PointResult r = evalAt(k.build("hfa_setcolor"), {0, 0, 0});
    ASSERT_EQ(r.status, EvalStatus::Ok) << r.error;
    EXPECT_EQ(r.value, 1.0);
    ASSERT_EQ(r.attrs.size(), 3u);
    if (f >= 0)
      EXPECT_EQ(r.attrs, (V{0.1, 0.2, 0.3}));
    else
      EXPECT_EQ(r.attrs, (V{0, 0, 0}));
  }
}

TEST(LibAttributes, SetAttributesCopiesTheShorterLength) {
  LibCall k(3, 3);
  k.real(1).s().array({7, 8}, "src");
  PointResult r = evalAt(k.build("hfa_setattributes"), {0, 0, 0});
  EXPECT_EQ(r.attrs, (V{7, 8, 0}));
}

V unionRef(double f1, double f2, V out, const V& c1, const V& c2, int op, double& u) {
  u = f1 + f2 + std::sqrt(f1 * f1 + f2 * f2);
  if (u > -1e-6) {
    for (size_t i = 0; i < out.size(); ++i) {
      if (f1 >= 0 && f2 < 0)
        out[i] = c1[i];
      else if (f2 >= 0 && f1 < 0)
        out[i] = c2[i];
      else if (op == 0)
        out[i] = c1[i];
      else if (op == 1)
        out[i] = c2[i];
      else if (op == 2)
        out[i] = c1[i] + c2[i];
      else if (op == 3)
        out[i] = std::min(c1[i], c2[i]);
      else if (op == 4)
        out[i] = std::max(c1[i], c2[i]);
    }
  }
  return out;
}

TEST(LibAttributes, UnionAndLerp) {
  Rng r;
  for (int it = 0; it < 200; ++it) {
    double f1 = r.uni(-2, 2), f2 = r.uni(-2, 2);
    int op = it % 6;
    V c1 = r.vec(3, 0, 1), c2 = r.vec(3, 0, 1);
    LibCall k(3, 3);
    k.real(f1).real(f2).s().array(c1, "c1").array(c2, "c2").real(op);
    PointResult res = evalAt(k.build("hfa_union"), {0, 0, 0});
    double u;
    V want = unionRef(f1, f2, {0, 0, 0}, c1, c2, op, u);
    EXPECT_TRUE(near(res.value, u));
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(near(res.attrs[i], want[i]));

    double f = r.uni(-1, 2), fmin = r.uni(-0.5, 0.2), fmax = r.uni(0.8, 1.5);
    for (const char* name : {"hfa_lerp", "hfa_cerp"}) {
      LibCall l(3, 3);
      l.s().array(c1, "s1").array(c2, "s2").real(f).real(fmin).real(fmax);
      PointResult lr = evalAt(l.build(name), {0, 0, 0});
      double t = (f - fmin) / (fmax - fmin);
      EXPECT_TRUE(near(lr.value, t));
      for (int i = 0; i < 3; ++i) {
        double w = t < 0 ? c1[i] : t > 1 ? c2[i] : (1 - t) * c1[i] + t * c2[i];
        EXPECT_TRUE(near(lr.attrs[i], w));
      }
    }
  }
}

double scalar(const std::string& name, const V& reals) {
  LibCall k;
  for (double r : reals) k.real(r);
  return valueAt(k.build(name), {0, 0, 0});
}

TEST(LibAttributes, ScalarHelpers) {
  Rng r;
  for (int it = 0; it < 200; ++it) {
    double f = r.uni(-3, 3), a = r.uni(-2, 0), b = r.uni(0.1, 2), fr = r.uni(0.1, 4);
    double c = (1 + std::sin(fr * f)) / 2;
    EXPECT_TRUE(near(scalar("hfa_wave", {f, a, b, fr}), c * std::fabs(a - b) + std::min(a, b)));
    EXPECT_EQ(scalar("hfa_clamp", {f, a, b}), f < a ? a : f > b ? b : f);
    EXPECT_EQ(scalar("hfa_floor", {f}), static_cast<double>(static_cast<int>(f)));
    EXPECT_EQ(scalar("hfa_pulse", {f, b, a}), (f < a || f > b) ? 0.0 : 1.0);  // (f, upper, lower)
    EXPECT_EQ(scalar("hfa_step", {f, a}), f < a ? 0.0 : 1.0);
    double t = (f - a) / (b - a);
    double ss = f > b ? 1 : f < a ? 0 : t * t * (3 - 2 * t);
    EXPECT_TRUE(near(scalar("hfa_smoothstep", {9, 9, 9, f, a, b}), ss));
    double m = f - static_cast<int>(f / b) * b;
    if (m < 0) m += b;
    EXPECT_TRUE(near(scalar("hfa_modulo", {f, b}), m));
  }
}

}  // namespace
}  // namespace hfc::test
