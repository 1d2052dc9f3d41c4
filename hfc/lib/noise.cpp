// hfLib noise (hflib.md §1, §4): Gardner's deterministic solid noise hfNoiseG and its
// normalised attribute form hfA_NoiseG. (The Perlin-based hfA_NoiseP/hfA_Turbulence are in
// perlin.cpp.)
#include <cmath>

#include "hfc/lib/lib_util.h"

namespace hfc::lib {

// Gardner series product Sx*Sy*Sz at absolute coordinates (amp a1, frequency a2).
ValueId gardner(Builder& b, ValueId p[3], ValueId a1, ValueId a2, ValueId phase) {
  ValueId ax[3], s[3];
  for (int i = 0; i < 3; ++i) {
    ax[i] = b.mul(a2, p[i]);
    s[i] = b.unary(Op::Sin, ax[i]);
  }
  ValueId a1d = b.div(a1, b.constant(1.17));
  ValueId ser[3];
  for (int i = 0; i < 3; ++i) {
    ValueId other = s[(i + 2) % 3];  // x uses sz, y uses sx, z uses sy
    ValueId s2 =
        b.mul(a1d, b.unary(Op::Sin, b.add(b.div(ax[i], b.constant(1.35)), b.mul(phase, other))));
    ser[i] = b.add(b.mul(a1, s[i]), s2);
  }
  return b.mul(b.mul(ser[0], ser[1]), ser[2]);
}

namespace {

HF_LIB_FN(noiseG, "hfNoiseG") {
  if (!k.x3()) return k.sentinel();
  ValueId p[3];
  k.point(0, p);
  return gardner(b, p, k.real(1), k.real(2), k.real(3));
}

// (SS - cmin)/(cmax - cmin), cmin = (-(2.17/1.17))^3, amp 1.
HF_LIB_FN(aNoiseG, "hfA_NoiseG") {
  ValueId p[3];
  k.point(0, p);
  ValueId ss = gardner(b, p, b.constant(1.0), k.real(1), k.real(2));
  double c = 2.17 / 1.17;
  double cmin = std::pow(-1.0 * c, 3), cmax = -cmin;
  return b.div(b.sub(ss, b.constant(cmin)), b.constant(cmax - cmin));
}

}  // namespace

void addPerlin(Table& t);

void addNoise(Table& t) {
  t.push_back({"hfnoiseg", {A, R, R, R}, noiseG});
  t.push_back({"hfa_noiseg", {A, R, R}, aNoiseG});
  addPerlin(t);
}

}  // namespace hfc::lib
