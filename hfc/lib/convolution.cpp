// hfLib convolution surfaces with the Cauchy kernel 1/(1 + S^2 r^2)^2 (Sherstyuk;
// hflib.md §1): points, line segments, polylines and the radius form hfConvLineR. The C
// code exit()s on a zero-length segment: here that is a compile error when the length is
// a compile-time zero, else the strict division by l reports a domain error at that point.
#include <cmath>

#include "hfc/lib/lib_util.h"

namespace hfc::lib {
namespace {

// Closed-form line kernel for the segment b -> e (values), at point p, width S.
// Returns the term; l is the segment length.
ValueId lineKernel(Builder& b, ValueId p[3], ValueId bg[3], ValueId en[3], ValueId S, ValueId* lOut,
                   bool qSquared) {
  ValueId e[3], d[3];
  for (int i = 0; i < 3; ++i) e[i] = b.sub(en[i], bg[i]);
  ValueId l = b.unary(Op::Sqrt, sumSq3(b, e[0], e[1], e[2]));
  ValueId xx = kNoValue;
  for (int i = 0; i < 3; ++i) {
    ValueId a = b.div(e[i], l);
    d[i] = b.sub(p[i], bg[i]);
    ValueId t = b.mul(d[i], a);
    xx = xx == kNoValue ? t : b.add(xx, t);
  }
  ValueId dd = sumSq3(b, d[0], d[1], d[2]);
  ValueId S2 = b.mul(S, S);
  ValueId one = b.constant(1.0), two = b.constant(2.0);
  ValueId pp = b.unary(Op::Sqrt, b.add(one, b.mul(S2, b.sub(dd, b.mul(xx, xx)))));
  ValueId q2 = b.add(one, b.mul(S2, b.sub(b.add(dd, b.mul(l, l)), b.mul(b.mul(two, l), xx))));
  ValueId qq = q2;
  if (!qSquared) {  // hfConvLine takes q = sqrt(...) and multiplies q*q
    ValueId q = b.unary(Op::Sqrt, q2);
    qq = b.mul(q, q);
  }
  ValueId p2 = b.mul(pp, pp);
  ValueId lx = b.sub(l, xx);
  ValueId t1 = b.div(xx, b.mul(b.mul(two, p2), b.add(p2, b.mul(b.mul(S2, xx), xx))));
  ValueId t2 = b.div(lx, b.mul(b.mul(two, p2), qq));
  ValueId at =
      b.add(b.unary(Op::Atan, b.div(b.mul(S, xx), pp)), b.unary(Op::Atan, b.div(b.mul(S, lx), pp)));
  ValueId t3 = b.div(at, b.mul(b.mul(b.mul(b.mul(two, S), pp), pp), pp));
  if (lOut) *lOut = l;
  return b.add(b.add(t1, t2), t3);
}

// Compile error when a segment is constant and of zero length (the C code exit()s).
void checkZeroSegment(Call& k, ValueId bg[3], ValueId en[3], int seg) {
  double s = 0;
  for (int i = 0; i < 3; ++i) {
    double u, v;
    if (!k.constValue(bg[i], u) || !k.constValue(en[i], v)) return;
    s += (v - u) * (v - u);
  }
  if (s == 0.0)
    k.error("segment " + std::to_string(seg + 1) +
            ": tips of the segment take the same coordinate");
}

HF_LIB_FN(convPoint, "hfConvPoint") {
  if (!k.x3()) return k.sentinel();
  ValueId p[3];
  k.point(0, p);
  int n = k.size(2);
  ValueId f = b.constant(0.0);
  for (int i = 0; i < n; ++i) {
    ValueId d[3];
    for (int j = 0; j < 3; ++j) d[j] = b.sub(p[j], k.elem(1, 3 * i + j));
    ValueId S = k.elem(2, i);
    ValueId den = b.add(b.constant(1.0), b.mul(b.mul(S, S), sumSq3(b, d[0], d[1], d[2])));
    f = b.add(f, b.div(b.constant(1.0), b.mul(den, den)));
  }
  return b.sub(f, k.real(3));
}

HF_LIB_FN(convLine, "hfConvLine") {
  if (!k.x3()) return k.sentinel();
  ValueId p[3];
  k.point(0, p);
  int n = k.size(3);
  ValueId f = b.constant(0.0);
  for (int i = 0; i < n; ++i) {
    ValueId bg[3], en[3];
    for (int j = 0; j < 3; ++j) {
      bg[j] = k.elem(1, 3 * i + j);
      en[j] = k.elem(2, 3 * i + j);
    }
    checkZeroSegment(k, bg, en, i);
    f = b.add(f, lineKernel(b, p, bg, en, k.elem(3, i), nullptr, false));
  }
  return b.sub(f, k.real(4));
}

HF_LIB_FN(convCurve, "hfConvCurve") {
  if (!k.x3()) return k.sentinel();
  ValueId p[3];
  k.point(0, p);
  int n = k.size(2);
  ValueId f = b.constant(0.0);
  for (int i = 0; i < n; ++i) {
    ValueId bg[3], en[3];
    for (int j = 0; j < 3; ++j) {
      bg[j] = k.elem(1, 3 * i + j);
      en[j] = k.elem(1, 3 * (i + 1) + j);
    }
    checkZeroSegment(k, bg, en, i);
    f = b.add(f, lineKernel(b, p, bg, en, k.elem(2, i), nullptr, false));
  }
  return b.sub(f, k.real(3));
}

// S = 1 (R >= 1) or 1/R; f accumulates while below 1 and is clamped to 1; the threshold
// of the last segment is subtracted.
HF_LIB_FN(convLineR, "hfConvLineR") {
  if (!k.x3()) return k.sentinel();
  ValueId p[3];
  k.point(0, p);
  ValueId R = k.real(3);
  ValueId small = lt(b, R, b.constant(1.0));
  ValueId S = b.select(small, b.div(b.constant(1.0), guardDen(b, small, R)), b.constant(1.0));
  ValueId S2 = b.mul(S, S), R2 = b.mul(R, R);
  int n = k.size(2) / 3;
  ValueId f = b.constant(0.0), T = b.constant(0.0);
  ValueId one = b.constant(1.0), two = b.constant(2.0);
  for (int i = 0; i < n; ++i) {
    ValueId bg[3], en[3], l;
    for (int j = 0; j < 3; ++j) {
      bg[j] = k.elem(1, 3 * i + j);
      en[j] = k.elem(2, 3 * i + j);
    }
    ValueId term = lineKernel(b, p, bg, en, S, &l, true);
    ValueId pT = b.unary(Op::Sqrt, b.add(one, b.mul(S2, R2)));
    ValueId qT2 = b.add(one, b.mul(S2, b.add(R2, b.mul(l, l))));
    ValueId pT2 = b.mul(pT, pT);
    T = b.add(
        b.div(l, b.mul(b.mul(two, pT2), qT2)),
        b.div(b.unary(Op::Atan, b.div(b.mul(S, l), pT)), b.mul(b.mul(b.mul(two, S), pT2), pT)));
    ValueId acc = b.add(f, term);
    acc = b.select(gt(b, acc, one), one, acc);
    f = b.select(lt(b, f, one), acc, f);
  }
  return b.sub(f, T);
}

}  // namespace

void addConvolutionShapes(Table& t);

void addConvolution(Table& t) {
  t.push_back({"hfconvpoint", {A, A, A, R}, convPoint});
  t.push_back({"hfconvline", {A, A, A, A, R}, convLine});
  t.push_back({"hfconvliner", {A, A, A, R}, convLineR});
  t.push_back({"hfconvcurve", {A, A, A, R}, convCurve});
  addConvolutionShapes(t);
}

}  // namespace hfc::lib
