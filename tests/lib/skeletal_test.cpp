// Blobby, metaball (strict r < d) and soft objects against transcriptions of hflib.md.
#include "lib_harness.h"

namespace hfc::test {
namespace {

using V = std::vector<double>;

double callSkeletal(const std::string& name, const std::vector<V>& arrays, double T, const V& p) {
  LibCall k;
  k.x();
  for (const V& a : arrays) k.array(a);
  k.real(T);
  return valueAt(k.build(name), p);
}

double r2(const V& p, const V& x0, const V& y0, const V& z0, int i) {
  double dx = p[0] - x0[i], dy = p[1] - y0[i], dz = p[2] - z0[i];
  return dx * dx + dy * dy + dz * dz;
}

TEST(LibSkeletal, BlobbyMetaballSoft) {
  Rng r;
  for (int it = 0; it < 300; ++it) {
    int n = 1 + it % 4;
    V x0 = r.vec(n, -2, 2), y0 = r.vec(n, -2, 2), z0 = r.vec(n, -2, 2);
    V a = r.vec(n, 0.3, 2), b = r.vec(n, 0.5, 2), d = r.vec(n, 0.5, 3);
    if (it % 5 == 0) d[0] = -1;  // inactive metaball
    V p = r.vec(3, -4, 4);
    double T = r.uni(0, 1);
    double blob = 0, mb = 0, soft = 0;
    for (int i = 0; i < n; ++i) {
      double q = r2(p, x0, y0, z0, i);
      blob += b[i] * std::exp(-a[i] * q);
      if (d[i] > 0) {
        double rr = std::sqrt(q), rd = rr / d[i];
        if (rr <= d[i] / 3)
          mb += b[i] * (1 - 3 * rd * rd);
        else if (rr < d[i])
          mb += 1.5 * b[i] * (1 - rd) * (1 - rd);
      }
      if (std::sqrt(q) <= d[i]) {
        double d2 = d[i] * d[i];
        soft +=
            1 - 22 * q / (9 * d2) + 17 * q * q / (9 * d2 * d2) - 4 * q * q * q / (9 * d2 * d2 * d2);
      }
    }
    EXPECT_TRUE(near(callSkeletal("hfblobby", {x0, y0, z0, a, b}, T, p), blob - T));
    EXPECT_TRUE(near(callSkeletal("hfmetaball", {x0, y0, z0, b, d}, T, p), mb - T));
    EXPECT_TRUE(near(callSkeletal("hfsoft", {x0, y0, z0, d}, T, p), soft - T));
  }
  // At exactly r = d the metaball contributes nothing (strict r < d).
  EXPECT_EQ(callSkeletal("hfmetaball", {{0}, {0}, {0}, {1}, {2}}, 0, {2, 0, 0}), 0.0);
}

}  // namespace
}  // namespace hfc::test
