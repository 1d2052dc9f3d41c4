// SARDF operations hfDUni / hfDInt / hfDSub against a transcription of uni_sardef_1,
// int_sardef_1 and calc_roots_of_quartic (sardf.c, quartic.c), plus their defining
// properties: outside the blending regions the result is exactly one of the arguments.
#include "lib_harness.h"

namespace hfc::test {
namespace {

// calc_roots_of_quartic(1, c3, c2, c1, c0), c0 != 0, general cubic branch: value[1].
double quartic1(double a3, double a2, double a1, double a0) {
  double C3 = -8, C2 = 4 * a2, C1 = 8 * a0 - 2 * a1 * a3, C0 = a1 * a1 - a0 * (4 * a2 - a3 * a3);
  double k = -C2 / (3 * C3), p = (3 * C3 * C1 - C2 * C2) / (-3 * C3 * C3);
  double q = (2 * C2 * C2 * C2 - 9 * C3 * C2 * C1 + 27 * C3 * C3 * C0) / (-27 * C3 * C3 * C3);
  double pe = p * p / 27 * p, w = q / 4 * q - pe, hi;
  if (w < 0) {
    double a = std::acos(std::max(-1.0, std::min(1.0, q / (2 * std::sqrt(pe))))) / 3,
           t = std::sqrt(p * 1.33333333333333);
    hi = std::max(t * std::cos(a) + k,
                  std::max(t * std::cos(a + 2 * M_PI / 3) + k, t * std::cos(a + 4 * M_PI / 3) + k));
  } else if (w == 0) {
    hi = 2 * std::cbrt(q / 2) + k;
  } else {
    hi = std::cbrt(q / 2 + std::sqrt(w)) + std::cbrt(q / 2 - std::sqrt(w)) + k;
  }
  std::vector<double> roots;
  double b = std::sqrt(hi * hi - a0), m = (a3 * hi - a1) / (2 * b);
  for (double s : {1.0, -1.0}) {
    double B = a3 / 2 + s * m, C = hi + s * b, d = B * B - 4 * C;
    if (d == 0)
      roots.push_back(-B / 2);
    else if (d > 0) {
      roots.push_back((-B + std::sqrt(d)) / 2);
      roots.push_back((-B - std::sqrt(d)) / 2);
    }
  }
  return roots.size() > 1 ? roots[1] : std::nan("");
}

double uni(double x, double y, double R, double al) {
  if (std::fabs(x) < 1e-7 && std::fabs(y) < 1e-7) return 0;
  if (std::fabs(x) < 1e-7) return y > 0 ? y : 0;
  if (std::fabs(y) < 1e-7) return x > 0 ? x : 0;
  if (y > 0 && x < 0) return y;
  if (x > 0 && y < 0) return x;
  if (x > 0 && y > 0) {
    double g = 1 / std::tan(al), g2 = std::tan(al), gt = x / y;
    if (gt < g && gt > g2) {
      double t = std::tan(al), aa = t * t + 2 * t - 1, b = -2 * t * (x + y), c = x * x + y * y;
      return (-b - std::sqrt(b * b - 4 * aa * c)) / (2 * aa);
    }
    if (gt >= g) return x;
    if (gt <= g2) return y;
    return 0;
  }
  double lim2 = (x + 2 * R) * (x + 2 * R) + (y + 2 * R) * (y + 2 * R);
  if (x >= -R || y >= -R || (x >= -2 * R && y >= -2 * R && lim2 >= R * R)) {
    double xx = -x * x / (4 * R), yy = -y * y / (4 * R);
    if (x <= yy && y <= xx) {
      double m = quartic1(-4 * std::sqrt(R), -4 * R, -4 * std::sqrt(R) * (x + y), -(x * x + y * y));
      return -m * m;
    }
    if (y > xx) return y;
    if (yy < x) return x;
    return 0;
  }
  if (y <= x + R && y >= x - R) {
    double b = -2 * x - 4 * R - 2 * y, c = x * x + y * y + R * R + 2 * x * R + 2 * y * R,
           ds = b * b - 8 * c;
    return ds >= 0 ? (-b - std::sqrt(ds)) / 4 : 0;
  }
  return y < x - R ? x : y > x + R ? y : 0;
}

double inter(double x, double y, double R, double al) {
  if (std::fabs(x) < 1e-7 && std::fabs(y) < 1e-7) return 0;
  if (std::fabs(y) < 1e-7) return x > 0 ? 0 : x;
  if (std::fabs(x) < 1e-7) return y > 0 ? 0 : y;
  if (x < 0 && y > 0) return x;
  if (y < 0 && x > 0) return y;
  if (x > 0 && y > 0) {
    double lim = (x - 2 * R) * (x - 2 * R) + (y - 2 * R) * (y - 2 * R);
    if (x <= R || y <= R || (x <= 2 * R && y <= 2 * R && lim >= R * R)) {
      double xx = x * x / (4 * R), yy = y * y / (4 * R);
      if (xx <= y && yy <= x) {
        double m =
            quartic1(-4 * std::sqrt(R), -4 * R, 4 * (x + y) * std::sqrt(R), -(x * x + y * y));
        return m * m;
      }
      if (xx > y) return y;
      if (yy > x) return x;
      return 0;
    }
    if (y <= x + R && y >= x - R) {
      double b = -2 * x + 4 * R - 2 * y, c = x * x + y * y + R * R - 2 * x * R - 2 * y * R,
             ds = b * b - 8 * c;
      return ds >= 0 ? (-b + std::sqrt(ds)) / 4 : 0;
    }
    return y < x - R ? y : y > x + R ? x : 0;
  }
  double g = 1 / std::tan(al), g2 = std::tan(al), gt = x / y;
  if (gt < g && gt > g2) {
    double t = std::tan(al), aa = 1 - t * t - 2 * t, b = 2 * t * (x + y), c = -x * x - y * y;
    return (-b - std::sqrt(b * b - 4 * aa * c)) / (2 * aa);
  }
  if (gt >= g) return x;
  if (gt <= g2) return y;
  return 0;
}

double op(const char* name, double f1, double f2, double r, double al) {
  LibCall k;
  k.real(f1).real(f2).real(r).real(al);
  return valueAt(k.build(name), {0, 0, 0});
}

TEST(LibSardf, MatchesTranscription) {
  Rng rng;
  for (int it = 0; it < 1200; ++it) {
    double x = rng.uni(-3, 3), y = rng.uni(-3, 3), R = rng.uni(0.2, 1.5), al = rng.uni(0.2, 0.7);
    if (it % 7 == 0) y = 0;
    double wu = uni(x, y, R, al), wi = inter(x, y, R, al), ws = inter(x, -y, R, al);
    EXPECT_TRUE(near(op("hfduni", x, y, R, al), wu, 1e-7))
        << x << " " << y << " " << R << " " << al;
    EXPECT_TRUE(near(op("hfdint", x, y, R, al), wi, 1e-7))
        << x << " " << y << " " << R << " " << al;
    EXPECT_TRUE(near(op("hfdsub", x, y, R, al), ws, 1e-7))
        << x << " " << y << " " << R << " " << al;
  }
}

TEST(LibSardf, ExactOutsideTheBlend) {
  EXPECT_EQ(op("hfduni", -2, 1.5, 0.5, 0.5), 1.5);  // quadrant II: the positive one
  EXPECT_EQ(op("hfduni", 1.5, -2, 0.5, 0.5), 1.5);
  EXPECT_EQ(op("hfdint", -2, 1.5, 0.5, 0.5), -2.0);  // the negative one
  EXPECT_EQ(op("hfdint", 3, 2.2, 0.5, 0.5), 2.2);    // quadrant I, strip, beyond the band
  EXPECT_EQ(op("hfduni", -3, -2.2, 0.5, 0.5), -2.2);
}

}  // namespace
}  // namespace hfc::test
