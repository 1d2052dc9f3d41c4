// Colour maps: look-up tables (first matching interval), the checkerboard, and the
// RGB <-> HSV conversions against transcriptions of the hfA_* C functions.
#include "lib_harness.h"

namespace hfc::test {
namespace {

using V = std::vector<double>;

V lookUpRef(double t, int nOut, const V& attrs, const V& map, bool smooth) {
  int n = static_cast<int>(map.size());
  V out(nOut);
  if (t < map[0]) {
    for (int j = 0; j < nOut; ++j) out[j] = attrs[j];
    return out;
  }
  for (int i = 0; i < n - 1; ++i)
    if (t >= map[i] && t < map[i + 1]) {
      double l = (t - map[i]) / (map[i + 1] - map[i]);
      for (int j = 0; j < nOut; ++j)
        out[j] = smooth ? (1 - l) * attrs[nOut * i + j] + l * attrs[nOut * (i + 1) + j]
                        : attrs[nOut * i + j];
      return out;
    }
  for (int j = 0; j < nOut; ++j) out[j] = attrs[nOut * (n - 1) + j];
  return out;
}

TEST(LibColourMaps, LookUpTables) {
  Rng r;
  V map = {0, 0.3, 0.6, 1};
  for (int it = 0; it < 200; ++it) {
    V attrs = r.vec(12, 0, 1);
    double t = r.uni(-0.3, 1.3);
    for (bool smooth : {false, true}) {
      LibCall k(3, 3);
      k.real(t).s().array(attrs, "attrs").array(map, "map");
      PointResult res =
          evalAt(k.build(smooth ? "hfa_smoothlookuptable" : "hfa_lookuptable"), {0, 0, 0});
      ASSERT_EQ(res.status, EvalStatus::Ok) << res.error;
      EXPECT_EQ(res.value, 1.0);
      V want = lookUpRef(t, 3, attrs, map, smooth);
      for (int j = 0; j < 3; ++j) EXPECT_TRUE(near(res.attrs[j], want[j])) << t;
    }
  }
}

TEST(LibColourMaps, CheckerBoard) {
  Rng r;
  V block = {1, 0.5, 2}, gap = {0.5, 0.25, 1}, cb = {1, 0, 0}, cg = {0, 0, 1};
  for (int it = 0; it < 300; ++it) {
    V p = r.vec(3, -5, 5);
    LibCall k(3, 3);
    k.x().array(block, "block").array(gap, "gap").s().array(cb, "cb").array(cg, "cg");
    PointResult res = evalAt(k.build("hfa_checkerboard"), p);
    bool in = true;
    for (int i = 0; i < 3; ++i) {
      double per = gap[i] + block[i], lo = per * std::floor(p[i] / per);
      in = in && p[i] > lo && p[i] < lo + block[i];
    }
    EXPECT_EQ(res.attrs, in ? cb : cg);
  }
}

V rgbToHsv(double r, double g, double b) {
  double mn = std::min(r, std::min(g, b)), mx = std::max(r, std::max(g, b)), d = mx - mn;
  double s = mx > 0 ? d / mx : 0, h = 0;
  if (d > 0) {
    if (mx == r && mx != g) h += (g - b) / d;
    if (mx == g && mx != b) h += 2 + (b - r) / d;
    if (mx == b && mx != r) h += 4 + (r - g) / d;
    h *= 60;
  }
  return {h, s, mx};
}
V hsvToRgb(double h, double s, double v) {
  while (h < 0) h += 360;
  while (h > 360) h -= 360;
  double r, g, b;
  if (h < 120)
    r = (120 - h) / 60, g = h / 60, b = 0;
  else if (h < 240)
    r = 0, g = (240 - h) / 60, b = (h - 120) / 60;
  else
    r = (h - 240) / 60, g = 0, b = (360 - h) / 60;
  r = std::min(r, 1.0), g = std::min(g, 1.0), b = std::min(b, 1.0);
  return {(1 - s + s * r) * v, (1 - s + s * g) * v, (1 - s + s * b) * v};
}

V convert(const char* name, const V& in) {
  LibCall k(3, 3);
  k.array(in, "in").s();
  PointResult res = evalAt(k.build(name), {0, 0, 0});
  EXPECT_EQ(res.status, EvalStatus::Ok) << res.error;
  return res.attrs;
}

TEST(LibColourMaps, RgbHsv) {
  Rng r;
  for (int it = 0; it < 200; ++it) {
    V c = r.vec(3, 0, 1);
    if (it % 10 == 0) c[1] = c[0];  // ties
    V want = rgbToHsv(c[0], c[1], c[2]), got = convert("hfa_rgbtohsv", c);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(near(got[i], want[i]));
    V hsv = {r.uni(-800, 800), r.uni(0, 1), r.uni(0, 1)};
    want = hsvToRgb(hsv[0], hsv[1], hsv[2]);
    got = convert("hfa_hsvtorgb", hsv);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(near(got[i], want[i]));
  }
}

}  // namespace
}  // namespace hfc::test

namespace hfc::test {
namespace {

V splineRef(const V& knot, int n, double x, double xmin, double xmax) {
  static const double cr[4][4] = {
      {-0.5, 1.5, -1.5, 0.5}, {1.0, -2.5, 2.0, -0.5}, {-0.5, 0.0, 0.5, 0.0}, {0.0, 1.0, 0.0, 0.0}};
  int size = static_cast<int>(knot.size()) / n;
  V s(n);
  x = (x - xmin) / (xmax - xmin);
  if (x < 0) {
    for (int i = 0; i < n; ++i) s[i] = knot[i];
  } else if (x > 1) {
    for (int i = 0; i < n; ++i) s[i] = knot[(size - 1) * n + i];
  } else {
    int nspans = size - 3;
    x *= nspans;
    int span = static_cast<int>(x);
    if (span >= nspans) span = nspans - 3;
    x -= span;
    for (int i = 0; i < n; ++i) {
      double c[4];
      for (int r = 0; r < 4; ++r) {
        c[r] = 0;
        for (int j = 0; j < 4; ++j) c[r] += cr[r][j] * knot[(span + j) * n + i];
      }
      s[i] = ((c[0] * x + c[1]) * x + c[2]) * x + c[3];
    }
  }
  return s;
}

TEST(LibColourMaps, CatmullRomSpline) {
  Rng r;
  for (int it = 0; it < 200; ++it) {
    V knots = r.vec(3 * 7, 0, 1);
    double x = r.uni(-0.5, 2.5);
    LibCall k(3, 3);
    k.s().array(knots, "knots").real(x).real(0).real(2);
    PointResult res = evalAt(k.build("hfa_spline"), {0, 0, 0});
    ASSERT_EQ(res.status, EvalStatus::Ok) << res.error;
    V want = splineRef(knots, 3, x, 0, 2);
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(near(res.attrs[i], want[i])) << x;
  }
}

}  // namespace
}  // namespace hfc::test

namespace hfc::test {
namespace {

double gardnerN(double x, double y, double z, double ph, double a2) {
  double sx = std::sin(a2 * x), sy = std::sin(a2 * y), sz = std::sin(a2 * z), a1d = 1 / 1.17;
  double S = (sx + a1d * std::sin(a2 * x / 1.35 + ph * sz)) *
             (sy + a1d * std::sin(a2 * y / 1.35 + ph * sx)) *
             (sz + a1d * std::sin(a2 * z / 1.35 + ph * sy));
  double c = 2.17 / 1.17, cmin = std::pow(-c, 3), cmax = -cmin;
  return (S - cmin) / (cmax - cmin);
}

TEST(LibColourMaps, CirclesAndCrackles) {
  Rng r;
  V map = {0, 0.25, 0.5, 0.75, 1.0};
  for (int it = 0; it < 200; ++it) {
    V p = r.vec(3, -4, 4), attrs = r.vec(3 * 5 + 1, 0, 1);
    // circles
    double v = std::fmod(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), 1.0);
    V a2 = attrs;
    a2[map.size()] = 1.1;  // attrs[n_map] = 1.1 (0-based n_map) before the look-up
    V want = {0, 0, 0};
    for (int i = 0; i < 4; ++i)
      if (v >= map[i] && v < map[i + 1]) {
        for (int j = 0; j < 3; ++j) want[j] = a2[3 * i + j];
        break;
      }
    LibCall k(3, 3);
    k.x().s().array(attrs, "attrs").array(map, "map");
    PointResult res = evalAt(k.build("hfa_circles"), p);
    ASSERT_EQ(res.status, EvalStatus::Ok) << res.error;
    for (int j = 0; j < 3; ++j) EXPECT_TRUE(near(res.attrs[j], want[j]));
    // crackles
    double freq = r.uni(0.5, 3), ph = (std::fabs(p[0]) + std::fabs(p[1]) + std::fabs(p[2])) / 3;
    double sum = (-1 + 2 * gardnerN(p[0], p[0], p[2], ph, freq)) +
                 (-1 + 2 * gardnerN(p[1], p[1], p[0], ph, freq)) +
                 (-1 + 2 * gardnerN(p[2], p[2], p[1], ph, freq));
    int ci = static_cast<int>((sum - std::floor(sum)) * 1000.0);
    double cv = (1 + std::sin(ci * 2.0 * M_PI / 1000.0)) / 2;
    want = {0, 0, 0};
    for (int i = 0; i < 4; ++i)
      if (cv >= map[i] && cv < map[i + 1])
        for (int j = 0; j < 3; ++j) want[j] = a2[3 * i + j];
    LibCall c(3, 3);
    c.x().s().real(freq).array(attrs, "attrs").array(map, "map");
    PointResult cr = evalAt(c.build("hfa_crackles"), p);
    ASSERT_EQ(cr.status, EvalStatus::Ok) << cr.error;
    for (int j = 0; j < 3; ++j) EXPECT_TRUE(near(cr.attrs[j], want[j]));
  }
}

}  // namespace
}  // namespace hfc::test
