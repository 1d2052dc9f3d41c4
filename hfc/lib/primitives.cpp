// hfLib primitives (hflib.md §1): quadrics (sphere, ellipsoid, cylinders, cones), tori,
// the block and the superellipsoid. Each returns the sentinel when the x array passed does
// not have 3 elements; degenerate parameters that the C code checks at run time select the
// sentinel through Select (with guarded divisors, since Select evaluates both sides).
#include <cmath>

#include "hfc/lib/lib_util.h"

namespace hfc::lib {
namespace {

ValueId absLtEps(Builder& b, ValueId v) { return lt(b, b.unary(Op::Abs, v), b.constant(kEps)); }

HF_LIB_FN(sphere, "hfSphere") {
  if (!k.x3()) return k.sentinel();
  ValueId d[3];
  k.centred(0, 1, d);
  ValueId r = k.real(2);
  return b.sub(b.sub(b.sub(b.mul(r, r), b.sq(d[0])), b.sq(d[1])), b.sq(d[2]));
}

HF_LIB_FN(ellipsoid, "hfEllipsoid") {
  if (!k.x3()) return k.sentinel();
  ValueId d[3];
  k.centred(0, 1, d);
  ValueId s[3] = {k.real(2), k.real(3), k.real(4)};
  ValueId bad = lor(b, lor(b, absLtEps(b, s[0]), absLtEps(b, s[1])), absLtEps(b, s[2]));
  ValueId ok = b.unary(Op::Not, bad);
  ValueId f = b.constant(1.0);
  for (int i = 0; i < 3; ++i) f = b.sub(f, b.sq(b.div(d[i], guardDen(b, ok, s[i]))));
  return b.select(bad, k.sentinel(), f);
}

// R*R - (two axes squared); `skip` is the cylinder's axis.
ValueId cylinder(Call& k, Builder& b, int skip) {
  if (!k.x3()) return k.sentinel();
  ValueId d[3];
  k.centred(0, 1, d);
  ValueId r = k.real(2);
  ValueId f = b.mul(r, r);
  for (int i = 0; i < 3; ++i)
    if (i != skip) f = b.sub(f, b.sq(d[i]));
  return f;
}
HF_LIB_FN(cylX, "hfCylinderX") { return cylinder(k, b, 0); }
HF_LIB_FN(cylY, "hfCylinderY") { return cylinder(k, b, 1); }
HF_LIB_FN(cylZ, "hfCylinderZ") { return cylinder(k, b, 2); }

// 1 - (u/a)^2 - (v/b)^2 over the two axes other than `skip`.
ValueId ellCyl(Call& k, Builder& b, int skip) {
  if (!k.x3()) return k.sentinel();
  ValueId d[3];
  k.centred(0, 1, d);
  ValueId s0 = k.real(2), s1 = k.real(3);
  ValueId bad = lor(b, absLtEps(b, s0), absLtEps(b, s1));
  ValueId ok = b.unary(Op::Not, bad);
  ValueId f = b.constant(1.0);
  ValueId sc[2] = {guardDen(b, ok, s0), guardDen(b, ok, s1)};
  int j = 0;
  for (int i = 0; i < 3; ++i)
    if (i != skip) f = b.sub(f, b.sq(b.div(d[i], sc[j++])));
  return b.select(bad, k.sentinel(), f);
}
HF_LIB_FN(ellCylX, "hfEllCylX") { return ellCyl(k, b, 0); }
HF_LIB_FN(ellCylY, "hfEllCylY") { return ellCyl(k, b, 1); }
HF_LIB_FN(ellCylZ, "hfEllCylZ") { return ellCyl(k, b, 2); }

// axis^2 - (u/s0)^2 - (v/s1)^2 (no check of the scales, as in the C code).
ValueId cone(Call& k, Builder& b, int axis, ValueId s0, ValueId s1) {
  if (!k.x3()) return k.sentinel();
  ValueId d[3];
  k.centred(0, 1, d);
  ValueId f = b.sq(d[axis]);
  ValueId sc[2] = {s0, s1};
  int j = 0;
  for (int i = 0; i < 3; ++i)
    if (i != axis) f = b.sub(f, b.sq(b.div(d[i], sc[j++])));
  return f;
}
HF_LIB_FN(coneX, "hfConeX") { return cone(k, b, 0, k.real(2), k.real(2)); }
HF_LIB_FN(coneY, "hfConeY") { return cone(k, b, 1, k.real(2), k.real(2)); }
HF_LIB_FN(coneZ, "hfConeZ") { return cone(k, b, 2, k.real(2), k.real(2)); }
HF_LIB_FN(ellConeX, "hfEllConeX") { return cone(k, b, 0, k.real(2), k.real(3)); }
HF_LIB_FN(ellConeY, "hfEllConeY") { return cone(k, b, 1, k.real(2), k.real(3)); }
HF_LIB_FN(ellConeZ, "hfEllConeZ") { return cone(k, b, 2, k.real(2), k.real(3)); }

// r0^2 - X^2 - Y^2 - Z^2 - R^2 + 2R sqrt(u^2 + v^2), with the quartic zero-set hint
// -((X^2+Y^2+Z^2+R^2-r0^2)^2 - 4R^2 (u^2+v^2)) for the analytic method.
ValueId torus(Call& k, Builder& b, int axis) {
  if (!k.x3()) return k.sentinel();
  ValueId d[3];
  k.centred(0, 1, d);
  ValueId R = k.real(2), r0 = k.real(3);
  ValueId sq[3] = {b.sq(d[0]), b.sq(d[1]), b.sq(d[2])};
  ValueId ring = kNoValue;
  for (int i = 0; i < 3; ++i)
    if (i != axis) ring = ring == kNoValue ? sq[i] : b.add(ring, sq[i]);
  ValueId f = b.mul(r0, r0);
  for (int i = 0; i < 3; ++i) f = b.sub(f, sq[i]);
  f = b.sub(f, b.mul(R, R));
  f = b.add(f, b.mul(b.mul(b.constant(2.0), R), b.unary(Op::Sqrt, ring)));
  ValueId all = b.sub(b.add(sum3(b, sq[0], sq[1], sq[2]), b.mul(R, R)), b.mul(r0, r0));
  ValueId quartic = b.neg(b.sub(b.sq(all), b.mul(b.mul(b.constant(4.0), b.mul(R, R)), ring)));
  return b.zeroSetHint(f, quartic);
}
HF_LIB_FN(torusX, "hfTorusX") { return torus(k, b, 0); }
HF_LIB_FN(torusY, "hfTorusY") { return torus(k, b, 1); }
HF_LIB_FN(torusZ, "hfTorusZ") { return torus(k, b, 2); }

// Box [v, v+d]: R-intersection of the three slab quadratics (ALPHA = 0).
HF_LIB_FN(block, "hfBlock") {
  if (!k.x3()) return k.sentinel();
  ValueId slab[3];
  ValueId dd[3] = {k.real(2), k.real(3), k.real(4)};
  for (int i = 0; i < 3; ++i) {
    ValueId x = k.elem(0, i), v = k.elem(1, i);
    slab[i] = b.mul(b.sub(x, v), b.sub(b.add(v, dd[i]), x));
  }
  ValueId f = rInt(b, rInt(b, slab[0], slab[1]), slab[2]);
  ValueId zero = b.constant(0.0);
  ValueId bad = lor(b, lor(b, lt(b, dd[0], zero), lt(b, dd[1], zero)), lt(b, dd[2], zero));
  return b.select(bad, k.sentinel(), f);
}

// 1 - (|X/a|^(2/s2) + |Y/b|^(2/s2))^(s2/s1) - |Z/c|^(2/s1), with C pow.
HF_LIB_FN(superell, "hfSuperell") {
  if (!k.x3()) return k.sentinel();
  ValueId d[3];
  k.centred(0, 1, d);
  ValueId p[5] = {k.real(2), k.real(3), k.real(4), k.real(5), k.real(6)};
  ValueId bad = absLtEps(b, p[0]);
  for (int i = 1; i < 5; ++i) bad = lor(b, bad, absLtEps(b, p[i]));
  ValueId ok = b.unary(Op::Not, bad);
  ValueId g[5];
  for (int i = 0; i < 5; ++i) g[i] = guardDen(b, ok, p[i]);
  ValueId two = b.constant(2.0);
  ValueId e2 = b.div(two, g[4]), e1 = b.div(two, g[3]);
  ValueId t[3];
  for (int i = 0; i < 3; ++i) t[i] = b.unary(Op::Abs, b.div(d[i], g[i]));
  ValueId inner = b.add(cPowNonNeg(b, t[0], e2), cPowNonNeg(b, t[1], e2));
  ValueId f = b.sub(b.sub(b.constant(1.0), cPowNonNeg(b, inner, b.div(g[4], g[3]))),
                    cPowNonNeg(b, t[2], e1));
  return b.select(bad, k.sentinel(), f);
}

}  // namespace

void addPrimitives(Table& t) {
  t.push_back({"hfsphere", {A, A, R}, sphere});
  t.push_back({"hfellipsoid", {A, A, R, R, R}, ellipsoid});
  t.push_back({"hfcylinderx", {A, A, R}, cylX});
  t.push_back({"hfcylindery", {A, A, R}, cylY});
  t.push_back({"hfcylinderz", {A, A, R}, cylZ});
  t.push_back({"hfellcylx", {A, A, R, R}, ellCylX});
  t.push_back({"hfellcyly", {A, A, R, R}, ellCylY});
  t.push_back({"hfellcylz", {A, A, R, R}, ellCylZ});
  t.push_back({"hfconex", {A, A, R}, coneX});
  t.push_back({"hfconey", {A, A, R}, coneY});
  t.push_back({"hfconez", {A, A, R}, coneZ});
  t.push_back({"hfellconex", {A, A, R, R}, ellConeX});
  t.push_back({"hfellconey", {A, A, R, R}, ellConeY});
  t.push_back({"hfellconez", {A, A, R, R}, ellConeZ});
  t.push_back({"hftorusx", {A, A, R, R}, torusX});
  t.push_back({"hftorusy", {A, A, R, R}, torusY});
  t.push_back({"hftorusz", {A, A, R, R}, torusZ});
  t.push_back({"hfblock", {A, A, R, R, R}, block});
  t.push_back({"hfsuperell", {A, A, R, R, R, R, R}, superell});
}

}  // namespace hfc::lib
