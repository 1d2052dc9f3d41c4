// Gardner noise: hfNoiseG and the normalised attribute hfA_NoiseG.
#include "lib_harness.h"

namespace hfc::test {
namespace {

using V = std::vector<double>;

double gardner(const V& x, double a1, double a2, double ph) {
  double sx = std::sin(a2 * x[0]), sy = std::sin(a2 * x[1]), sz = std::sin(a2 * x[2]);
  double a1d = a1 / 1.17;
  double Sx = a1 * sx + a1d * std::sin(a2 * x[0] / 1.35 + ph * sz);
  double Sy = a1 * sy + a1d * std::sin(a2 * x[1] / 1.35 + ph * sx);
  double Sz = a1 * sz + a1d * std::sin(a2 * x[2] / 1.35 + ph * sy);
  return Sx * Sy * Sz;
}

TEST(LibNoise, Gardner) {
  Rng r;
  for (int it = 0; it < 300; ++it) {
    V p = r.vec(3, -8, 8);
    double amp = r.uni(0.5, 3), freq = r.uni(0.2, 2), ph = r.uni(0, 2);
    LibCall k;
    k.x().real(amp).real(freq).real(ph);
    EXPECT_TRUE(near(valueAt(k.build("hfnoiseg"), p), gardner(p, amp, freq, ph)));
    LibCall a;
    a.x().real(freq).real(ph);
    double c = std::pow(2.17 / 1.17, 3);
    EXPECT_TRUE(near(valueAt(a.build("hfa_noiseg"), p), (gardner(p, 1, freq, ph) + c) / (2 * c)));
  }
}

}  // namespace
}  // namespace hfc::test
