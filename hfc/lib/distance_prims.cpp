// hfLib distance primitives (hflib.md §1, SARDF family): double cones, the general
// cylinder, tori (with the quartic zero-set hint) and the ellipsoid distance by Newton
// iteration (an IR loop of at most 128 steps, stopping at |s| < 1e-6 as the C code does).
#include "hfc/lib/lib_util.h"

namespace hfc::lib {
namespace {

// -(sqrt(u^2 + v^2) cos(atan R) - |axis| sin(atan R)); sentinel -11111111111.0.
ValueId dcone(Call& k, Builder& b, int axis) {
  if (!k.x3()) return k.c(-11111111111.0);
  ValueId d[3];
  k.centred(0, 1, d);
  ValueId t = b.unary(Op::Atan, k.real(2));
  int u = axis == 0 ? 2 : 0, v = axis == 1 ? 2 : 1;  // X: (z,y), Y: (x,z), Z: (x,y)
  if (axis == 1) {
    u = 0;
    v = 2;
  }
  ValueId ring = b.unary(Op::Sqrt, b.add(b.sq(d[u]), b.sq(d[v])));
  ValueId dist = b.sub(b.mul(ring, b.unary(Op::Cos, t)),
                       b.mul(b.unary(Op::Abs, d[axis]), b.unary(Op::Sin, t)));
  return b.neg(dist);
}
HF_LIB_FN(dconeX, "hfDConeX") { return dcone(k, b, 0); }
HF_LIB_FN(dconeY, "hfDConeY") { return dcone(k, b, 1); }
HF_LIB_FN(dconeZ, "hfDConeZ") { return dcone(k, b, 2); }

// R - |cross(u, c - p)| / |u|; sentinel -11111111111.1.
HF_LIB_FN(dcylinder, "hfDCylinder") {
  if (!k.x3()) return k.c(-11111111111.1);
  ValueId x21[3], x10[3];
  for (int i = 0; i < 3; ++i) {
    ValueId c = k.elem(1, i);
    x21[i] = b.sub(b.add(c, k.elem(2, i)), c);
    x10[i] = b.sub(c, k.elem(0, i));
  }
  ValueId cp0 = b.sub(b.mul(x21[1], x10[2]), b.mul(x10[1], x21[2]));
  ValueId cp1 = b.sub(b.mul(x21[2], x10[0]), b.mul(x21[0], x10[2]));
  ValueId cp2 = b.sub(b.mul(x21[0], x10[1]), b.mul(x21[1], x10[0]));
  ValueId d1 = sumSq3(b, cp0, cp1, cp2);
  ValueId d2 = sumSq3(b, x21[0], x21[1], x21[2]);
  return b.sub(k.real(3), b.unary(Op::Sqrt, b.div(d1, d2)));
}

// -(sqrt((sqrt(u^2+v^2) - R)^2 + axis^2) - r0), hinted with the torus quartic.
ValueId dtorus(Call& k, Builder& b, int axis) {
  if (!k.x3()) return k.sentinel();
  ValueId d[3];
  k.centred(0, 1, d);
  ValueId R = k.real(2), r0 = k.real(3);
  ValueId sq[3] = {b.sq(d[0]), b.sq(d[1]), b.sq(d[2])};
  ValueId ring = kNoValue;
  for (int i = 0; i < 3; ++i)
    if (i != axis) ring = ring == kNoValue ? sq[i] : b.add(ring, sq[i]);
  ValueId dr = b.sub(b.unary(Op::Sqrt, ring), R);
  ValueId f = b.neg(b.sub(b.unary(Op::Sqrt, b.add(b.sq(dr), sq[axis])), r0));
  ValueId all = b.sub(b.add(sum3(b, sq[0], sq[1], sq[2]), b.mul(R, R)), b.mul(r0, r0));
  ValueId quartic = b.neg(b.sub(b.sq(all), b.mul(b.mul(b.constant(4.0), b.mul(R, R)), ring)));
  return b.zeroSetHint(f, quartic);
}
HF_LIB_FN(dtorusX, "hfDTorusX") { return dtorus(k, b, 0); }
HF_LIB_FN(dtorusY, "hfDTorusY") { return dtorus(k, b, 1); }
HF_LIB_FN(dtorusZ, "hfDTorusZ") { return dtorus(k, b, 2); }

// Signed distance to the ellipsoid: Newton on t for
// s(t) = p^2 q^2 r^2 - a^2u^2 q^2 r^2 - b^2v^2 p^2 r^2 - c^2w^2 p^2 q^2, p = t + a^2, ...
HF_LIB_FN(dellipsoid, "hfDEllipsoid") {
  if (!k.x3()) return k.sentinel();
  ValueId x[3], c[3], d[3];
  for (int i = 0; i < 3; ++i) {
    x[i] = k.elem(0, i);
    c[i] = k.elem(1, i);
    d[i] = b.sub(x[i], c[i]);
  }
  ValueId ax[3] = {k.real(2), k.real(3), k.real(4)};
  ValueId bad = lt(b, b.unary(Op::Abs, ax[0]), b.constant(kEps));
  for (int i = 1; i < 3; ++i) bad = lor(b, bad, lt(b, b.unary(Op::Abs, ax[i]), b.constant(kEps)));
  ValueId ok = b.unary(Op::Not, bad);
  ValueId g[3], a2[3], m[3];
  for (int i = 0; i < 3; ++i) {
    g[i] = guardDen(b, ok, ax[i]);
    a2[i] = b.mul(g[i], g[i]);
    m[i] = b.mul(a2[i], b.mul(d[i], d[i]));  // a2u2, b2v2, c2w2
  }
  ValueId ratio = sumSq3(b, b.div(d[0], g[0]), b.div(d[1], g[1]), b.div(d[2], g[2]));
  ValueId inside = lt(b, ratio, b.constant(1.0));
  ValueId length = b.unary(Op::Sqrt, sumSq3(b, d[0], d[1], d[2]));
  ValueId mx = g[0];
  for (int i = 1; i < 3; ++i) mx = b.select(gt(b, g[i], mx), g[i], mx);
  int tSlot = b.newSlot("hfdellipsoid.t");
  int iSlot = b.newSlot("hfdellipsoid.i");
  b.store(tSlot, b.select(inside, b.constant(0.0), b.mul(mx, length)));
  b.store(iSlot, b.constant(0.0));
  b.beginLoop(200);
  {
    ValueId t = b.load(tSlot);
    ValueId p = b.add(t, a2[0]), q = b.add(t, a2[1]), r = b.add(t, a2[2]);
    ValueId p2 = b.mul(p, p), q2 = b.mul(q, q), r2 = b.mul(r, r);
    ValueId s = b.sub(b.sub(b.sub(b.mul(b.mul(p2, q2), r2), b.mul(b.mul(m[0], q2), r2)),
                            b.mul(b.mul(m[1], p2), r2)),
                      b.mul(b.mul(m[2], p2), q2));
    ValueId more = land(b, lt(b, b.load(iSlot), b.constant(128.0)),
                        ge(b, b.unary(Op::Abs, s), b.constant(1e-6)));
    b.loopTest(more);
    ValueId pq = b.mul(p, q), pr = b.mul(p, r), qr = b.mul(q, r), pqr = b.mul(b.mul(p, q), r);
    ValueId ds = b.sub(
        b.sub(b.sub(b.mul(pqr, b.add(b.add(qr, pr), pq)), b.mul(b.mul(m[0], qr), b.add(q, r))),
              b.mul(b.mul(m[1], pr), b.add(p, r))),
        b.mul(b.mul(m[2], pq), b.add(p, q)));
    ds = b.mul(b.constant(2.0), ds);
    b.store(tSlot, b.sub(t, b.div(s, ds)));
    b.store(iSlot, b.add(b.load(iSlot), b.constant(1.0)));
  }
  b.endLoop();
  ValueId t = b.load(tSlot);
  ValueId diff[3];
  for (int i = 0; i < 3; ++i) {
    ValueId closest = b.div(b.add(b.mul(a2[i], x[i]), b.mul(t, c[i])), b.add(t, a2[i]));
    diff[i] = b.sub(closest, x[i]);
  }
  ValueId dist = b.unary(Op::Sqrt, sumSq3(b, diff[0], diff[1], diff[2]));
  return b.select(bad, k.sentinel(), b.select(inside, dist, b.neg(dist)));
}

}  // namespace

void addDistancePrimitives(Table& t) {
  t.push_back({"hfdconex", {A, A, R}, dconeX});
  t.push_back({"hfdconey", {A, A, R}, dconeY});
  t.push_back({"hfdconez", {A, A, R}, dconeZ});
  t.push_back({"hfdcylinder", {A, A, A, R}, dcylinder});
  t.push_back({"hfdellipsoid", {A, A, R, R, R}, dellipsoid});
  t.push_back({"hfdtorusx", {A, A, R, R}, dtorusX});
  t.push_back({"hfdtorusy", {A, A, R, R}, dtorusY});
  t.push_back({"hfdtorusz", {A, A, R, R}, dtorusZ});
}

}  // namespace hfc::lib
