// hfLib Perlin noise attributes hfA_NoiseP(x) and hfA_Turbulence(x, freq).
//
// The original (perlin.h, Ebert et al.'s noise3) fills a permutation table and random unit
// gradients with srand(time(NULL)) on first use, so its values differ on every run. frep
// keeps noise3's structure (lattice cells, cubic s-curve t^2(3-2t), trilinear blend of the
// corner gradients' dot products) but replaces the random tables by a fixed, documented,
// IR-only hash so that every backend (double CPU, float GPU) computes the same field:
//   * cell index i = floor(v), made non-negative mod 289;
//   * permutation perm(k) = mod((34 k + 1) k, 289) (the permutation polynomial of the
//     webgl-noise family; exact in float32 for k < 578), hash = perm(perm(perm(ix)+iy)+iz);
//   * gradient = one of Perlin's 12 cube-edge directions (improved noise, 2002) chosen by
//     h mod 16, divided by sqrt(2) so that it has unit length like noise3's gradients.
// Every call of either function adds a LibContext warning announcing the deviation.
#include <cmath>

#include "hfc/lib/lib_util.h"

namespace hfc::lib {
namespace {

ValueId mod289(Builder& b, ValueId v) {
  ValueId m = b.constant(289.0);
  ValueId r = b.binary(Op::Fmod, v, m);
  return b.select(lt(b, r, b.constant(0.0)), b.add(r, m), r);
}
ValueId perm(Builder& b, ValueId k) {
  ValueId t = b.mul(b.add(b.mul(k, b.constant(34.0)), b.constant(1.0)), k);
  return b.binary(Op::Fmod, t, b.constant(289.0));
}

// Dot product of the hashed gradient with (x, y, z).
ValueId grad(Builder& b, ValueId h, ValueId x, ValueId y, ValueId z) {
  ValueId hh = b.binary(Op::Fmod, h, b.constant(16.0));
  ValueId u = b.select(lt(b, hh, b.constant(8.0)), x, y);
  ValueId xz = b.select(
      lor(b, b.binary(Op::EqEps, hh, b.constant(12.0)), b.binary(Op::EqEps, hh, b.constant(14.0))),
      x, z);
  ValueId v = b.select(lt(b, hh, b.constant(4.0)), y, xz);
  ValueId bit0 = ge(b, b.binary(Op::Fmod, hh, b.constant(2.0)), b.constant(1.0));
  ValueId bit1 =
      ge(b, b.binary(Op::Fmod, b.unary(Op::Floor, b.div(hh, b.constant(2.0))), b.constant(2.0)),
         b.constant(1.0));
  ValueId su = b.select(bit0, b.neg(u), u), sv = b.select(bit1, b.neg(v), v);
  return b.mul(b.add(su, sv), b.constant(1.0 / std::sqrt(2.0)));
}

ValueId sCurve(Builder& b, ValueId t) {
  return b.mul(b.mul(t, t), b.sub(b.constant(3.0), b.mul(b.constant(2.0), t)));
}
ValueId lerp(Builder& b, ValueId t, ValueId a, ValueId c) {
  return b.add(a, b.mul(t, b.sub(c, a)));
}

void warnFixedTables(Call& k) {
  k.warning(
      "deviation: the original seeds its Perlin tables with srand(time(NULL)) (different every "
      "run); "
      "frep uses fixed deterministic tables (mod-289 permutation polynomial, 12 edge gradients), "
      "see hfc/lib/perlin.cpp");
}

}  // namespace

// noise3 at point p with the fixed tables.
ValueId perlinNoise3(Builder& b, const ValueId p[3]) {
  ValueId i0[3], i1[3], r0[3], r1[3], s[3];
  for (int a = 0; a < 3; ++a) {
    ValueId fl = b.unary(Op::Floor, p[a]);
    r0[a] = b.sub(p[a], fl);
    r1[a] = b.sub(r0[a], b.constant(1.0));
    i0[a] = mod289(b, fl);
    i1[a] = b.add(i0[a], b.constant(1.0));  // perm is periodic mod 289, no wrap needed
    s[a] = sCurve(b, r0[a]);
  }
  ValueId px[2] = {perm(b, i0[0]), perm(b, i1[0])};
  ValueId pxy[2][2];
  for (int dx = 0; dx < 2; ++dx)
    for (int dy = 0; dy < 2; ++dy) pxy[dx][dy] = perm(b, b.add(px[dx], dy ? i1[1] : i0[1]));
  ValueId plane[2];
  for (int dz = 0; dz < 2; ++dz) {
    ValueId row[2];
    for (int dy = 0; dy < 2; ++dy) {
      ValueId c[2];
      for (int dx = 0; dx < 2; ++dx) {
        ValueId h = perm(b, b.add(pxy[dx][dy], dz ? i1[2] : i0[2]));
        c[dx] = grad(b, h, dx ? r1[0] : r0[0], dy ? r1[1] : r0[1], dz ? r1[2] : r0[2]);
      }
      row[dy] = lerp(b, s[0], c[0], c[1]);
    }
    plane[dz] = lerp(b, s[1], row[0], row[1]);
  }
  return lerp(b, s[2], plane[0], plane[1]);
}

namespace {

HF_LIB_FN(noiseP, "hfA_NoiseP") {
  warnFixedTables(k);
  ValueId p[3];
  k.point(0, p);
  return perlinNoise3(b, p);
}

// sum over f = freq, freq/2, ... while f >= 1 of |2 noise3(x f) - 1| / f
HF_LIB_FN(turbulence, "hfA_Turbulence") {
  warnFixedTables(k);
  ValueId p[3];
  k.point(0, p);
  int fSlot = b.newSlot("hfa_turbulence.freq");
  int tSlot = b.newSlot("hfa_turbulence.t");
  b.store(fSlot, k.real(1));
  b.store(tSlot, b.constant(0.0));
  b.beginLoop(b.program().loopCap);
  {
    ValueId f = b.load(fSlot);
    b.loopTest(ge(b, f, b.constant(1.0)));
    ValueId q[3];
    for (int i = 0; i < 3; ++i) q[i] = b.mul(p[i], f);
    ValueId n = perlinNoise3(b, q);
    ValueId term = b.div(b.unary(Op::Abs, b.sub(b.mul(b.constant(2.0), n), b.constant(1.0))), f);
    b.store(tSlot, b.add(b.load(tSlot), term));
    b.store(fSlot, b.div(f, b.constant(2.0)));
  }
  b.endLoop();
  return b.load(tSlot);
}

}  // namespace

void addPerlin(Table& t) {
  t.push_back({"hfa_noisep", {A}, noiseP});
  t.push_back({"hfa_turbulence", {A, R}, turbulence});
}

}  // namespace hfc::lib
