// Bezier volume: Bernstein sum with the original's y/z swap of the basis index, R-
// intersected with the bounding-box slabs.
#include "lib_harness.h"

namespace hfc::test {
namespace {

using V = std::vector<double>;

double bern(int i, int n, double u) {
  double c = 1;
  for (int k = 1; k <= i; ++k) c = c * (n - i + k) / k;
  return c * std::pow(u, i) * std::pow(1 - u, n - i);
}
double rint2(double a, double b) { return a + b - std::sqrt(a * a + b * b); }

TEST(LibBezier, VolumeMatchesFormula) {
  Rng r;
  const int l = 3, m = 2, n = 4;
  V box = {-2, -1, -2.5, 2, 3, 1.5};  // xmin ymin zmin xmax ymax zmax
  for (int it = 0; it < 100; ++it) {
    V w = r.vec(l * m * n, -1, 1), p = r.vec(3, -3, 3);
    LibCall k;
    k.x().real(l).real(m).real(n).array(box, "bbox").array(w, "w");
    double got = valueAt(k.build("hfbeziervolume"), p);
    double u = (p[0] - box[0]) / (box[3] - box[0]);
    double v = (p[2] - box[2]) / (box[5] - box[2]);  // the z coordinate drives the m basis
    double t = (p[1] - box[1]) / (box[4] - box[1]);
    double B = 0;
    for (int i = 0; i < l; ++i)
      for (int j = 0; j < m; ++j)
        for (int q = 0; q < n; ++q)
          B += bern(i, l - 1, u) * bern(j, m - 1, v) * bern(q, n - 1, t) * w[i * m * n + j * n + q];
    double xt = (p[0] - box[0]) * (box[3] - p[0]), yt = (p[1] - box[1]) * (box[4] - p[1]),
           zt = (p[2] - box[2]) * (box[5] - p[2]);
    EXPECT_TRUE(near(got, rint2(rint2(rint2(xt, yt), zt), B)));
  }
}

TEST(LibBezier, NonConstantCountsAreACompileError) {
  LibCall k;
  k.x();
  LibArg a;
  a.value = k.b.input(0);  // l from the point: not a compile-time constant
  k.args.push_back(a);
  k.real(2).real(2).array({0, 0, 0, 1, 1, 1}, "bbox").array(V(8, 0.5), "w");
  k.build("hfbeziervolume");
  EXPECT_FALSE(k.ctx.errors.empty());
}

}  // namespace
}  // namespace hfc::test
