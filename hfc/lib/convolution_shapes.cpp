// hfLib convolution triangles and meshes with the Cauchy kernel (hfConvTriangle.c,
// hfConvMesh.c): each triangle is reordered so that its longest edge is a1-a2 (the C code's
// two rotations, as Selects), split at the foot b of the height from a3, and integrated in
// closed form with atan. hfConvMesh reads its vertices through 1-based (int) indices, as a
// run-time indexed load. hfConvArc: the closed-form arc (see below).
#include "hfc/lib/lib_util.h"

namespace hfc::lib {
namespace {

struct Vec {
  ValueId v[3];
};

ValueId dist(Builder& b, const Vec& p, const Vec& q) {
  return b.unary(Op::Sqrt,
                 sumSq3(b, b.sub(q.v[0], p.v[0]), b.sub(q.v[1], p.v[1]), b.sub(q.v[2], p.v[2])));
}
Vec pick(Builder& b, ValueId cond, const Vec& p, const Vec& q) {
  Vec r;
  for (int i = 0; i < 3; ++i) r.v[i] = b.select(cond, p.v[i], q.v[i]);
  return r;
}

// One triangle's term (arc1 + arc2 + arc3)/(2 q S) at point x.
ValueId triangleTerm(Builder& b, const Vec& x, Vec a1, Vec a2, Vec a3, ValueId S) {
  ValueId l0 = dist(b, a1, a2), l1 = dist(b, a2, a3), l2 = dist(b, a3, a1);
  ValueId rotA = land(b, ge(b, l1, l2), gt(b, l1, l0));  // (a2, a3, a1)
  ValueId rotB =
      land(b, b.unary(Op::Not, rotA), land(b, ge(b, l2, l1), gt(b, l2, l0)));  // (a3, a1, a2)
  Vec n1 = pick(b, rotA, a2, pick(b, rotB, a3, a1));
  Vec n2 = pick(b, rotA, a3, pick(b, rotB, a1, a2));
  Vec n3 = pick(b, rotA, a1, pick(b, rotB, a2, a3));
  a1 = n1;
  a2 = n2;
  a3 = n3;
  ValueId len0 = dist(b, a1, a2);
  Vec a21, a13, bb, d, u, v;
  for (int i = 0; i < 3; ++i) {
    a21.v[i] = b.sub(a2.v[i], a1.v[i]);
    a13.v[i] = b.sub(a1.v[i], a3.v[i]);
  }
  ValueId dot =
      sum3(b, b.mul(a21.v[0], a13.v[0]), b.mul(a21.v[1], a13.v[1]), b.mul(a21.v[2], a13.v[2]));
  ValueId t = b.div(b.neg(dot), b.sq(len0));
  for (int i = 0; i < 3; ++i) {
    bb.v[i] = b.add(a1.v[i], b.mul(t, a21.v[i]));
    d.v[i] = b.sub(x.v[i], bb.v[i]);
    u.v[i] = b.sub(a2.v[i], bb.v[i]);
    v.v[i] = b.sub(a3.v[i], bb.v[i]);
  }
  ValueId ul = b.unary(Op::Sqrt, sumSq3(b, u.v[0], u.v[1], u.v[2]));
  ValueId vl = b.unary(Op::Sqrt, sumSq3(b, v.v[0], v.v[1], v.v[2]));
  for (int i = 0; i < 3; ++i) {
    u.v[i] = b.div(u.v[i], ul);
    v.v[i] = b.div(v.v[i], vl);
  }
  ValueId d2 = sumSq3(b, d.v[0], d.v[1], d.v[2]);
  ValueId uu = sum3(b, b.mul(d.v[0], u.v[0]), b.mul(d.v[1], u.v[1]), b.mul(d.v[2], u.v[2]));
  ValueId vv = sum3(b, b.mul(d.v[0], v.v[0]), b.mul(d.v[1], v.v[1]), b.mul(d.v[2], v.v[2]));
  ValueId h = dist(b, bb, a3), e1 = dist(b, bb, a1), e2 = dist(b, bb, a2);
  ValueId one = b.constant(1.0), two = b.constant(2.0);
  ValueId g = b.sub(vv, h);
  ValueId m = b.add(b.mul(e2, g), b.mul(uu, h));
  ValueId kk = b.sub(b.mul(uu, h), b.mul(e1, g));
  ValueId C2 = b.sub(b.add(b.div(one, b.sq(S)), d2), b.sq(uu));
  ValueId C = b.unary(Op::Sqrt, C2);
  ValueId q = b.sub(C2, b.sq(vv));
  ValueId w = b.add(b.sub(C2, b.mul(b.mul(two, vv), h)), b.sq(h));
  ValueId hq = b.mul(b.sq(h), b.add(q, b.sq(uu)));
  ValueId cross = b.mul(b.mul(b.mul(two, h), uu), g);
  ValueId A = b.unary(Op::Sqrt, b.sub(b.add(b.mul(b.sq(e1), w), hq), b.mul(e1, cross)));
  ValueId B = b.unary(Op::Sqrt, b.add(b.add(b.mul(b.sq(e2), w), hq), b.mul(e2, cross)));
  ValueId nn1 = b.add(e1, uu), nn2 = b.sub(e2, uu);
  ValueId nn3 = b.add(b.mul(e1, nn1), b.mul(vv, h));
  ValueId nn4 = b.sub(b.mul(b.neg(e1), uu), b.mul(g, h));
  ValueId nn5 = b.sub(b.mul(b.neg(e2), nn2), b.mul(vv, h));
  ValueId nn6 = b.add(b.mul(b.neg(e2), uu), b.mul(g, h));
  auto atanPair = [&](ValueId p, ValueId r, ValueId den) {
    return b.add(b.unary(Op::Atan, b.div(p, den)), b.unary(Op::Atan, b.div(r, den)));
  };
  ValueId arc1 = b.div(b.mul(kk, atanPair(nn3, nn4, A)), A);
  ValueId arc2 = b.div(b.mul(m, atanPair(nn5, nn6, B)), B);
  ValueId arc3 = b.div(b.mul(vv, atanPair(nn1, nn2, C)), C);
  return b.div(sum3(b, arc1, arc2, arc3), b.mul(b.mul(two, q), S));
}

Vec vertexAt(Call& k, int arr, int first) {
  Vec r;
  for (int i = 0; i < 3; ++i) r.v[i] = k.elem(arr, first + i);
  return r;
}

HF_LIB_FN(convTriangle, "hfConvTriangle") {
  if (!k.x3()) return k.sentinel();
  Vec x = vertexAt(k, 0, 0);
  int n = k.size(2);
  ValueId f = b.constant(0.0);
  for (int i = 0; i < n; ++i) {
    Vec a1 = vertexAt(k, 1, 9 * i), a2 = vertexAt(k, 1, 9 * i + 3), a3 = vertexAt(k, 1, 9 * i + 6);
    f = b.add(f, triangleTerm(b, x, a1, a2, a3, k.elem(2, i)));
  }
  return b.sub(f, k.real(3));
}

// vect[3*((int)tri[j]-1) + c], as a run-time indexed load (range-checked).
Vec meshVertex(Call& k, Builder& b, ValueId triIndex) {
  ValueId base = b.mul(b.constant(3.0), b.sub(b.unary(Op::Trunc, triIndex), b.constant(1.0)));
  Vec r;
  for (int c = 0; c < 3; ++c) r.v[c] = k.elemAt(1, b.add(base, b.constant(c)));
  return r;
}

HF_LIB_FN(convMesh, "hfConvMesh") {
  if (!k.x3()) return k.sentinel();
  Vec x = vertexAt(k, 0, 0);
  int n = k.size(3);
  ValueId f = b.constant(0.0);
  for (int i = 0; i < n; ++i) {
    Vec a1 = meshVertex(k, b, k.elem(2, 3 * i));
    Vec a2 = meshVertex(k, b, k.elem(2, 3 * i + 1));
    Vec a3 = meshVertex(k, b, k.elem(2, 3 * i + 2));
    f = b.add(f, triangleTerm(b, x, a1, a2, a3, k.elem(3, i)));
  }
  return b.sub(f, k.real(4));
}

// ---- hfConvArc (hfConvArc.c): closed-form Cauchy arc, PI = 3.141592 as in the C code.
constexpr double kArcPi = 3.141592;
constexpr double kRd = kArcPi / 180.0;

struct Rot {
  ValueId m[3][3];
};
// The C code's rotation matrix about the unit axis (i, j, k) with c = cos, s = sin.
Rot rotation(Builder& b, ValueId i, ValueId j, ValueId kk, ValueId c, ValueId s) {
  ValueId oc = b.sub(b.constant(1.0), c);
  ValueId ii = b.mul(i, i), jj = b.mul(j, j), kq = b.mul(kk, kk);
  ValueId ij = b.mul(i, j), jk = b.mul(j, kk), ki = b.mul(kk, i);
  ValueId is = b.mul(i, s), js = b.mul(j, s), ks = b.mul(kk, s);
  Rot r;
  r.m[0][0] = b.add(c, b.mul(ii, oc));
  r.m[0][1] = b.add(b.neg(ks), b.mul(ij, oc));
  r.m[0][2] = b.add(js, b.mul(ki, oc));
  r.m[1][0] = b.add(ks, b.mul(ij, oc));
  r.m[1][1] = b.add(c, b.mul(jj, oc));
  r.m[1][2] = b.add(b.neg(is), b.mul(jk, oc));
  r.m[2][0] = b.add(b.neg(js), b.mul(ki, oc));
  r.m[2][1] = b.add(is, b.mul(jk, oc));
  r.m[2][2] = b.add(c, b.mul(kq, oc));
  return r;
}
Vec apply(Builder& b, const Rot& r, const Vec& v) {
  Vec o;
  for (int a = 0; a < 3; ++a)
    o.v[a] =
        b.add(b.add(b.mul(r.m[a][0], v.v[0]), b.mul(r.m[a][1], v.v[1])), b.mul(r.m[a][2], v.v[2]));
  return o;
}
// 0.5 log((1+v)/(1-v)), guarded to 0 where `use` is false.
ValueId atanhG(Builder& b, ValueId v, ValueId use) {
  ValueId one = b.constant(1.0);
  ValueId ratio = b.div(b.add(one, v), guardDen(b, use, b.sub(one, v)));
  return b.mul(b.constant(0.5), b.unary(Op::Log, b.select(use, ratio, one)));
}
// One arc term f1 + f2 for the rotated point q, radius r, width S, arc angle th (radians).
ValueId arcTerm(Builder& b, const Vec& q, ValueId r, ValueId S, ValueId th) {
  ValueId one = b.constant(1.0), two = b.constant(2.0);
  ValueId S2 = b.mul(S, S), r2 = b.mul(r, r);
  ValueId a = b.mul(b.mul(b.mul(two, r), S), S);
  ValueId d2 = sumSq3(b, q.v[0], q.v[1], q.v[2]);
  ValueId bb = b.add(b.add(one, b.mul(r2, S2)), b.mul(S2, d2));
  ValueId u = b.add(one, b.mul(S2, d2));
  ValueId p2 = b.sub(b.add(b.neg(b.mul(b.mul(r2, r2), b.mul(S2, S2))),
                           b.mul(b.mul(b.mul(two, r2), S2),
                                 b.sub(b.mul(S2, b.sub(d2, b.mul(two, b.sq(q.v[2])))), one))),
                     b.sq(u));
  ValueId neg = lt(b, p2, b.constant(0.0));
  ValueId p1 = b.unary(Op::Sqrt, b.unary(Op::Abs, p2));
  ValueId p3 = b.mul(p1, p2);
  ValueId x = q.v[0], y = q.v[1];
  ValueId sn = b.unary(Op::Sin, th), cs = b.unary(Op::Cos, th);
  ValueId f1 =
      b.add(b.div(b.mul(bb, y), b.mul(b.mul(x, p2), b.sub(b.mul(a, x), bb))),
            b.div(b.sub(b.mul(b.mul(a, b.add(b.sq(x), b.sq(y))), sn), b.mul(bb, y)),
                  b.mul(b.mul(x, p2), b.sub(b.mul(a, b.add(b.mul(x, cs), b.mul(y, sn))), bb))));
  // tan(th/2) as sin * exp(-log cos): th/2 <= 1.570796 here, where cos > 0 but below EPS,
  // which the strict Tan would reject (the C code's tan is finite there).
  ValueId h = b.div(th, two), ch = b.unary(Op::Cos, h);
  ValueId cpos = gt(b, ch, b.constant(0.0));
  ValueId th2 = b.select(
      cpos,
      b.mul(b.unary(Op::Sin, h), b.unary(Op::Exp, b.neg(b.unary(Op::Log, guardDen(b, cpos, ch))))),
      b.unary(Op::Tan, b.select(cpos, b.constant(0.0), h)));
  ValueId w = b.mul(b.add(b.mul(a, x), bb), th2);
  ValueId ay = b.mul(a, y);
  ValueId fa =
      b.add(b.unary(Op::Atan, b.div(b.neg(ay), p1)), b.unary(Op::Atan, b.div(b.sub(ay, w), p1)));
  ValueId pos = b.unary(Op::Not, neg);
  ValueId fh = b.add(atanhG(b, b.div(ay, p1), pos), atanhG(b, b.div(b.sub(w, ay), p1), pos));
  ValueId f2 = b.div(b.mul(b.mul(two, bb), b.select(neg, fa, fh)), p3);
  return b.add(f1, f2);
}

// hfConvArc(x, center[3N], radius[N], theta[N], axis[3N], angle[N], S[N], T); N = size(S).
// Mutates its arrays as the C code does: angle[n] += EPS, theta[n] clamped to 360 and then
// to 180 when larger (the part beyond 180 degrees is added as a second half-arc rotated by
// -PI, inside an If region so that it is evaluated only when present).
HF_LIB_FN(convArc, "hfConvArc") {
  if (!k.x3()) return k.sentinel();
  Vec x = vertexAt(k, 0, 0);
  int n = k.size(6);
  int fSlot = b.newSlot("hfconvarc.f");
  b.store(fSlot, b.constant(0.0));
  for (int m = 0; m < n; ++m) {
    Vec cen = vertexAt(k, 1, 3 * m), d;
    for (int i = 0; i < 3; ++i) d.v[i] = b.sub(x.v[i], cen.v[i]);
    ValueId r = k.elem(2, m), S = k.elem(6, m);
    ValueId ang = b.add(k.elem(5, m), b.constant(kEps));
    k.setElem(5, m, ang);
    ValueId ax[3];
    for (int i = 0; i < 3; ++i) ax[i] = b.add(k.elem(4, 3 * m + i), b.constant(kEps));
    ValueId len = b.unary(Op::Sqrt, sumSq3(b, ax[0], ax[1], ax[2]));
    len = b.select(lt(b, len, b.constant(kEps)), b.constant(kEps), len);
    for (int i = 0; i < 3; ++i) ax[i] = b.div(ax[i], len);
    ValueId rad = b.mul(b.constant(kRd), b.neg(ang));
    Rot rot = rotation(b, ax[0], ax[1], ax[2], b.unary(Op::Cos, rad), b.unary(Op::Sin, rad));
    ValueId th = k.elem(3, m);
    th = b.select(gt(b, th, b.constant(360.0)), b.constant(360.0), th);
    ValueId over = gt(b, th, b.constant(180.0));
    b.beginIf(over);
    {
      ValueId overTh = b.mul(b.sub(th, b.constant(180.0)), b.constant(kRd));
      Vec t = apply(b, rot, d);
      Rot pi = rotation(b, b.constant(0.0), b.constant(0.0), b.constant(1.0),
                        b.constant(std::cos(kRd * -180.0)), b.constant(std::sin(kRd * -180.0)));
      Vec o = apply(b, pi, t);
      b.store(fSlot, b.add(b.load(fSlot), arcTerm(b, o, r, S, overTh)));
    }
    b.endIf();
    th = b.select(over, b.constant(180.0), th);
    k.setElem(3, m, th);
    Vec q = apply(b, rot, d);
    b.store(fSlot, b.add(b.load(fSlot), arcTerm(b, q, r, S, b.mul(th, b.constant(kRd)))));
  }
  return b.sub(b.load(fSlot), k.real(7));
}

}  // namespace

void addConvolutionShapes(Table& t) {
  t.push_back({"hfconvarc", {A, A, A, A, A, A, A, R}, convArc});
  t.push_back({"hfconvtriangle", {A, A, A, R}, convTriangle});
  t.push_back({"hfconvmesh", {A, A, A, A, R}, convMesh});
}

}  // namespace hfc::lib
