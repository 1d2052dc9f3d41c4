// hfLib Bezier volume hfBezierVolume(x, l, m, n, bbox, w) (hfBezierVolume.c, Bezier.c):
// a trivariate Bernstein sum over the normalised point, with the original's y/z swap of
// the basis index (v from x[3], t from x[2]), R-intersected with the bounding-box slabs.
// l, m, n must be compile-time constants (control-point counts, at most 21 each) so the sum
// unrolls; anything else is a compile error.
#include <cmath>

#include "hfc/lib/lib_util.h"

namespace hfc::lib {
namespace {

double binom(int n, int k) {
  double r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

// Bernstein basis values B_{i,deg}(u) for i = 0..deg.
std::vector<ValueId> bernstein(Builder& b, ValueId u, int deg) {
  std::vector<ValueId> out;
  ValueId om = b.sub(b.constant(1.0), u);
  for (int i = 0; i <= deg; ++i) {
    ValueId v = b.constant(binom(deg, i));
    for (int j = 0; j < i; ++j) v = b.mul(v, u);
    for (int j = 0; j < deg - i; ++j) v = b.mul(v, om);
    out.push_back(v);
  }
  return out;
}

HF_LIB_FN(bezierVolume, "hfBezierVolume") {
  if (!k.x3()) return k.sentinel();
  double dl, dm, dn;
  if (!k.constValue(k.real(1), dl) || !k.constValue(k.real(2), dm) ||
      !k.constValue(k.real(3), dn)) {
    k.error("l, m, n must be numeric constants (control-point counts)");
    return k.nan();
  }
  int l = static_cast<int>(dl), m = static_cast<int>(dm),
      n = static_cast<int>(dn);  // (int) as in C
  if (l < 1 || m < 1 || n < 1 || l > 21 || m > 21 || n > 21) {
    k.error("l, m, n must be between 1 and 21");
    return k.nan();
  }
  if (k.size(5) < l * m * n) {
    k.error("the weight array needs l*m*n = " + std::to_string(l * m * n) + " elements");
    return k.nan();
  }
  ValueId p[3];
  k.point(0, p);
  ValueId lo[3], hi[3];
  for (int i = 0; i < 3; ++i) {
    lo[i] = k.elem(4, i);  // bbox = xmin, ymin, zmin, xmax, ymax, zmax
    hi[i] = k.elem(4, 3 + i);
  }
  ValueId u = b.div(b.sub(p[0], lo[0]), b.sub(hi[0], lo[0]));
  ValueId v = b.div(b.sub(p[2], lo[2]), b.sub(hi[2], lo[2]));  // y/z swap, as the original
  ValueId t = b.div(b.sub(p[1], lo[1]), b.sub(hi[1], lo[1]));
  std::vector<ValueId> bu = bernstein(b, u, l - 1), bv = bernstein(b, v, m - 1),
                       bt = bernstein(b, t, n - 1);
  ValueId sum = b.constant(0.0);
  for (int i = 0; i < l; ++i)
    for (int j = 0; j < m; ++j)
      for (int q = 0; q < n; ++q)
        sum =
            b.add(sum, b.mul(b.mul(b.mul(bu[i], bv[j]), bt[q]), k.elem(5, i * m * n + j * n + q)));
  ValueId slab[3];
  for (int i = 0; i < 3; ++i) slab[i] = b.mul(b.sub(p[i], lo[i]), b.sub(hi[i], p[i]));
  ValueId cube = rInt(b, rInt(b, slab[0], slab[1]), slab[2]);
  return rInt(b, cube, sum);
}

}  // namespace

void addBezier(Table& t) { t.push_back({"hfbeziervolume", {A, R, R, R, A, A}, bezierVolume}); }

}  // namespace hfc::lib
