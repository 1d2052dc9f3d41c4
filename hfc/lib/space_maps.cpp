// hfLib space mappings (hflib.md §3): each loads elements 1..3 of its array argument,
// stores the mapped coordinates back into the same slots (the original mutates the array
// in place) and returns 1. Arrays with fewer than 3 elements are a compile error (the C
// code would read past the array); larger arrays keep their other elements.
#include "hfc/lib/lib_util.h"

namespace hfc::lib {
namespace {

void storePoint(Call& k, ValueId v[3]) {
  for (int i = 0; i < 3; ++i) k.setElem(0, i, v[i]);
}

HF_LIB_FN(shift3d, "hfShift3D") {
  ValueId p[3];
  k.point(0, p);
  for (int i = 0; i < 3; ++i) p[i] = b.sub(p[i], k.real(1 + i));
  storePoint(k, p);
  return k.c(1.0);
}
HF_LIB_FN(scale3d, "hfScale3D") {
  ValueId p[3];
  k.point(0, p);
  for (int i = 0; i < 3; ++i) p[i] = b.div(p[i], k.real(1 + i));
  storePoint(k, p);
  return k.c(1.0);
}

// Rotation of the pair (u, v) by th: u' = u cos + v sin, v' = -u sin + v cos.
void rotatePair(Builder& b, ValueId& u, ValueId& v, ValueId th) {
  ValueId c = b.unary(Op::Cos, th), s = b.unary(Op::Sin, th);
  ValueId nu = b.add(b.mul(u, c), b.mul(v, s));
  ValueId nv = b.add(b.mul(b.neg(u), s), b.mul(v, c));
  u = nu;
  v = nv;
}
// Axis a: X rotates (y, z), Y rotates (z, x), Z rotates (x, y).
void rotateAbout(Builder& b, ValueId p[3], int axis, ValueId th) {
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  rotatePair(b, p[u], p[v], th);
}
ValueId rotate(Call& k, Builder& b, int axis) {
  ValueId p[3];
  k.point(0, p);
  rotateAbout(b, p, axis, k.real(1));
  storePoint(k, p);
  return k.c(1.0);
}
HF_LIB_FN(rotX, "hfRotate3DX") { return rotate(k, b, 0); }
HF_LIB_FN(rotY, "hfRotate3DY") { return rotate(k, b, 1); }
HF_LIB_FN(rotZ, "hfRotate3DZ") { return rotate(k, b, 2); }

HF_LIB_FN(stretch3d, "hfStretch3D") {
  ValueId p[3];
  k.point(0, p);
  for (int i = 0; i < 3; ++i) {
    ValueId x0 = k.elem(1, i);
    p[i] = b.add(x0, b.div(b.sub(p[i], x0), k.real(2 + i)));
  }
  storePoint(k, p);
  return k.c(1.0);
}

// t = (p[axis] - a1)/(a2 - a1), theta = (1-t) th1 + t th2, rotate about the axis.
ValueId twist(Call& k, Builder& b, int axis) {
  ValueId p[3];
  k.point(0, p);
  ValueId a1 = k.real(1), a2 = k.real(2);
  ValueId t = b.div(b.sub(p[axis], a1), b.sub(a2, a1));
  ValueId th = b.add(b.mul(b.sub(b.constant(1.0), t), k.real(3)), b.mul(t, k.real(4)));
  rotateAbout(b, p, axis, th);
  storePoint(k, p);
  return k.c(1.0);
}
HF_LIB_FN(twistX, "hfTwistX") { return twist(k, b, 0); }
HF_LIB_FN(twistY, "hfTwistY") { return twist(k, b, 1); }
HF_LIB_FN(twistZ, "hfTwistZ") { return twist(k, b, 2); }

// scale = s1 below a1, s2 above a2, linear in between; |scale| < EPS -> 1; the two other
// coordinates are divided by it.
ValueId taper(Call& k, Builder& b, int axis) {
  ValueId p[3];
  k.point(0, p);
  ValueId a1 = k.real(1), a2 = k.real(2), s1 = k.real(3), s2 = k.real(4);
  ValueId below = lt(b, p[axis], a1), above = gt(b, p[axis], a2);
  ValueId mid = b.unary(Op::Not, lor(b, below, above));
  ValueId t = b.div(b.sub(p[axis], a1), guardDen(b, mid, b.sub(a2, a1)));
  ValueId lin = b.add(b.mul(b.sub(b.constant(1.0), t), s1), b.mul(t, s2));
  ValueId scale = b.select(below, s1, b.select(above, s2, lin));
  scale = b.select(lt(b, b.unary(Op::Abs, scale), b.constant(kEps)), b.constant(1.0), scale);
  for (int i = 0; i < 3; ++i)
    if (i != axis) p[i] = b.div(p[i], scale);
  storePoint(k, p);
  return k.c(1.0);
}
HF_LIB_FN(taperX, "hfTaperX") { return taper(k, b, 0); }
HF_LIB_FN(taperY, "hfTaperY") { return taper(k, b, 1); }
HF_LIB_FN(taperZ, "hfTaperZ") { return taper(k, b, 2); }

// For each control point (K = size(source)/3, applied in order):
// q_j = (xt_j - target_j)/(b_j (1 + |dt_j|)); cubic: r = |q| <= 1 -> w = (1-r)^3/(1+r);
// exp: w = exp(-|q|^2). xt -= w dt.
ValueId spaceMap(Call& k, Builder& b, bool cubic) {
  ValueId p[3];
  k.point(0, p);
  int n = k.size(1) / 3;
  for (int i = 0; i < n; ++i) {
    ValueId dt[3], q2 = kNoValue;
    for (int j = 0; j < 3; ++j) {
      ValueId to = k.elem(2, 3 * i + j);
      dt[j] = b.sub(to, k.elem(1, 3 * i + j));
      ValueId den = b.mul(k.elem(3, 3 * i + j),
                          b.add(b.constant(1.0), b.unary(Op::Sqrt, b.mul(dt[j], dt[j]))));
      ValueId q = b.div(b.sub(p[j], to), den);
      q2 = q2 == kNoValue ? b.mul(q, q) : b.add(q2, b.mul(q, q));
    }
    ValueId w;
    if (cubic) {
      ValueId r = b.unary(Op::Sqrt, q2);
      ValueId om = b.sub(b.constant(1.0), r);
      w = b.div(b.mul(b.mul(om, om), om), b.add(b.constant(1.0), r));
      w = b.select(le(b, r, b.constant(1.0)), w, b.constant(0.0));
      for (int j = 0; j < 3; ++j)
        p[j] = b.select(le(b, r, b.constant(1.0)), b.sub(p[j], b.mul(w, dt[j])), p[j]);
    } else {
      w = b.unary(Op::Exp, b.neg(q2));
      for (int j = 0; j < 3; ++j) p[j] = b.sub(p[j], b.mul(w, dt[j]));
    }
  }
  storePoint(k, p);
  return k.c(1.0);
}
HF_LIB_FN(mapCubic, "hfSpaceMapCubic") { return spaceMap(k, b, true); }
HF_LIB_FN(mapExp, "hfSpaceMapExp") { return spaceMap(k, b, false); }

}  // namespace

void addSpaceMaps(Table& t) {
  t.push_back({"hfshift3d", {A, R, R, R}, shift3d});
  t.push_back({"hfscale3d", {A, R, R, R}, scale3d});
  t.push_back({"hfrotate3dx", {A, R}, rotX});
  t.push_back({"hfrotate3dy", {A, R}, rotY});
  t.push_back({"hfrotate3dz", {A, R}, rotZ});
  t.push_back({"hfstretch3d", {A, A, R, R, R}, stretch3d});
  t.push_back({"hftwistx", {A, R, R, R, R}, twistX});
  t.push_back({"hftwisty", {A, R, R, R, R}, twistY});
  t.push_back({"hftwistz", {A, R, R, R, R}, twistZ});
  t.push_back({"hftaperx", {A, R, R, R, R}, taperX});
  t.push_back({"hftapery", {A, R, R, R, R}, taperY});
  t.push_back({"hftaperz", {A, R, R, R, R}, taperZ});
  t.push_back({"hfspacemapcubic", {A, A, A, A}, mapCubic});
  t.push_back({"hfspacemapexp", {A, A, A, A}, mapExp});
}

}  // namespace hfc::lib
