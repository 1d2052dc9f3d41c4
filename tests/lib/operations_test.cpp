// Operations on function values: displacement blends (sum of squares), SARDF rounded
// blends, sawtooth, against transcriptions of hflib.md §2.
#include "lib_harness.h"

namespace hfc::test {
namespace {

using V = std::vector<double>;

double ops(const std::string& name, const V& reals) {
  LibCall k;
  for (double r : reals) k.real(r);
  return valueAt(k.build(name), {0, 0, 0});
}

double dblend(double f1, double f2, double r, bool uni) {
  if (f2 <= f1 + r && f2 >= f1 - r) {
    double b = uni ? -2 * f1 - 4 * r - 2 * f2 : -2 * f1 + 4 * r - 2 * f2;
    double c = uni ? f1 * f1 + f2 * f2 + r * r + 2 * f1 * r + 2 * f2 * r
                   : f1 * f1 + f2 * f2 + r * r - 2 * f1 * r - 2 * f2 * r;
    double ds = b * b - 8 * c;
    if (ds < 0) return 0;
    return uni ? (-b - std::sqrt(ds)) / 4 : (-b + std::sqrt(ds)) / 4;
  }
  return uni ? std::max(f1, f2) : std::min(f1, f2);
}

TEST(LibOperations, Blends) {
  Rng r;
  for (int it = 0; it < 400; ++it) {
    double f1 = r.uni(-3, 3), f2 = r.uni(-3, 3), a0 = r.uni(-1, 1), a1 = r.uni(0.5, 2),
           a2 = r.uni(0.5, 2);
    double disp = a0 / (1 + (f1 / a1) * (f1 / a1) + (f2 / a2) * (f2 / a2));
    double root = std::sqrt(f1 * f1 + f2 * f2);
    EXPECT_TRUE(near(ops("hfblenduni", {f1, f2, a0, a1, a2}), f1 + f2 + root + disp));
    EXPECT_TRUE(near(ops("hfblendint", {f1, f2, a0, a1, a2}), f1 + f2 - root + disp));
    double rr = r.uni(0.1, 2);
    EXPECT_TRUE(near(ops("hfdblenduni", {f1, f2, rr}), dblend(f1, f2, rr, true)));
    EXPECT_TRUE(near(ops("hfdblendint", {f1, f2, rr}), dblend(f1, f2, rr, false)));
  }
}

TEST(LibOperations, Sawtooth) {
  Rng r;
  for (int it = 0; it < 100; ++it) {
    double t = r.uni(-3, 3), n = r.uni(-1, 12), a = r.uni(0.5, 2), f = r.uni(0.1, 3);
    int ni = static_cast<int>(n);
    double want = 0;
    if (ni > 1) {
      want = 0.5;
      for (int i = 1; i < ni; ++i) want -= std::sin(2 * M_PI * i * f * t) / i;
      want *= 2 / (a * M_PI);
    }
    EXPECT_TRUE(near(ops("hfsawtooth", {t, n, a, f}), want));
  }
}

}  // namespace
}  // namespace hfc::test
