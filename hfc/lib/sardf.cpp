// hfLib SARDF set operations (Fayolle et al., signed approximate real distance functions;
// sardf.c + quartic.c of the original): hfDUni = uni_sardef_1, hfDInt = int_sardef_1,
// hfDSub = int_sardef_1(f1, -f2, r, alpha). The C control flow (quadrant tests, the angle
// and strip approaches, fall-through to 0) becomes a Select chain; the quartic's root
// value[1] follows calc_roots_of_quartic exactly (resolvent cubic's largest root, the two
// quadratics' roots in order); where the C code would read an unset root, the result is
// NaN. Ratio tests gt = xt/yt < g are done as products (no division by a tiny yt).
#include <cmath>
#include <limits>

#include "hfc/lib/lib_util.h"

namespace hfc::lib {
namespace {

ValueId absLt(Builder& b, ValueId v, double e) { return lt(b, b.unary(Op::Abs, v), b.constant(e)); }
ValueId eq0(Builder& b, ValueId v) {
  ValueId z = b.constant(0.0);
  return land(b, ge(b, v, z), le(b, v, z));
}
// cbrt(v) = sign(v) exp(log|v| / 3), 0 at 0.
ValueId cbrt(Builder& b, ValueId v) {
  ValueId a = b.unary(Op::Abs, v);
  ValueId pos = gt(b, a, b.constant(0.0));
  ValueId r = b.unary(Op::Exp, b.div(b.unary(Op::Log, guardDen(b, pos, a)), b.constant(3.0)));
  r = b.select(lt(b, v, b.constant(0.0)), b.neg(r), r);
  return b.select(pos, r, b.constant(0.0));
}
ValueId sqrtPos(Builder& b, ValueId v) {  // sqrt of a value the branch guarantees >= 0
  return b.unary(Op::Sqrt, b.binary(Op::Max, v, b.constant(0.0)));
}

// value[1] of calc_roots_of_quartic(1, c3, c2, c1, c0) with c0 != 0.
ValueId quarticRoot1(Builder& b, ValueId a3, ValueId a2, ValueId a1, ValueId a0, ValueId use) {
  ValueId nan = b.constant(std::numeric_limits<double>::quiet_NaN());
  // resolvent cubic C3 x^3 + C2 x^2 + C1 x + C0, C3 = -8
  ValueId C3 = b.constant(-8.0), C2 = b.mul(b.constant(4.0), a2);
  ValueId C1 = b.sub(b.mul(b.constant(8.0), a0), b.mul(b.mul(b.constant(2.0), a1), a3));
  ValueId C0 = b.sub(b.mul(a1, a1), b.mul(a0, b.sub(b.mul(b.constant(4.0), a2), b.mul(a3, a3))));
  ValueId k = b.div(b.neg(C2), b.mul(b.constant(3.0), C3));
  ValueId p = b.div(b.sub(b.mul(b.mul(b.constant(3.0), C3), C1), b.mul(C2, C2)),
                    b.mul(b.constant(-3.0), b.mul(C3, C3)));
  ValueId qn = b.add(b.sub(b.mul(b.mul(b.mul(b.constant(2.0), C2), C2), C2),
                           b.mul(b.mul(b.mul(b.constant(9.0), C3), C2), C1)),
                     b.mul(b.mul(b.mul(b.constant(27.0), C3), C3), C0));
  ValueId q = b.div(qn, b.mul(b.constant(-27.0), b.mul(b.mul(C3, C3), C3)));
  ValueId pe = b.mul(b.div(b.mul(p, p), b.constant(27.0)), p);
  ValueId w = b.sub(b.mul(b.div(q, b.constant(4.0)), q), pe);
  ValueId wneg = lt(b, w, b.constant(0.0));
  // three real roots
  ValueId cos3a =
      b.div(q, b.mul(b.constant(2.0), b.unary(Op::Sqrt, b.select(wneg, pe, b.constant(1.0)))));
  cos3a = b.binary(Op::Max, b.constant(-1.0), b.binary(Op::Min, b.constant(1.0), cos3a));
  ValueId ang = b.div(b.unary(Op::Acos, cos3a), b.constant(3.0));
  ValueId t = sqrtPos(b, b.mul(p, b.constant(1.33333333333333)));
  ValueId r0 = b.add(b.mul(t, b.unary(Op::Cos, ang)), k);
  ValueId r1 = b.add(b.mul(t, b.unary(Op::Cos, b.add(ang, b.constant(2.0 * M_PI / 3.0)))), k);
  ValueId r2 = b.add(b.mul(t, b.unary(Op::Cos, b.add(ang, b.constant(4.0 * M_PI / 3.0)))), k);
  ValueId three = b.binary(Op::Max, r0, b.binary(Op::Max, r1, r2));
  ValueId one0 = b.add(b.mul(b.constant(2.0), cbrt(b, b.div(q, b.constant(2.0)))), k);
  ValueId sw = sqrtPos(b, w);
  ValueId half = b.div(q, b.constant(2.0));
  ValueId one1 = b.add(b.add(cbrt(b, b.add(half, sw)), cbrt(b, b.sub(half, sw))), k);
  ValueId hi = b.select(wneg, three, b.select(eq0(b, w), one0, one1));
  // two quadratics x^2 + B x + C
  ValueId bb = b.unary(Op::Sqrt, b.sub(b.mul(hi, hi), a0));  // a0 < 0
  ValueId m = b.div(b.sub(b.mul(a3, hi), a1), guardDen(b, use, b.mul(b.constant(2.0), bb)));
  ValueId h3 = b.div(a3, b.constant(2.0));
  ValueId B1 = b.add(h3, m), Cq1 = b.add(hi, bb), B2 = b.sub(h3, m), Cq2 = b.sub(hi, bb);
  ValueId d1 = b.sub(b.mul(B1, B1), b.mul(b.constant(4.0), Cq1));
  ValueId d2 = b.sub(b.mul(B2, B2), b.mul(b.constant(4.0), Cq2));
  ValueId two = b.constant(2.0);
  ValueId q1second = b.div(b.sub(b.neg(B1), sqrtPos(b, d1)), two);
  ValueId q2first =
      b.select(eq0(b, d2), b.div(b.neg(B2), two), b.div(b.add(b.neg(B2), sqrtPos(b, d2)), two));
  ValueId q2second = b.div(b.sub(b.neg(B2), sqrtPos(b, d2)), two);
  ValueId zero = b.constant(0.0);
  ValueId n1two = gt(b, d1, zero), n1one = eq0(b, d1);
  ValueId n2any = ge(b, d2, zero), n2two = gt(b, d2, zero);
  return b.select(n1two, q1second,
                  b.select(n1one, b.select(n2any, q2first, nan), b.select(n2two, q2second, nan)));
}

struct Tan {
  ValueId t, g;  // tan(alpha), 1/tan(alpha) (+inf when |tan| < EPS)
};
Tan tangent(Builder& b, ValueId alpha, ValueId use) {
  ValueId c = b.unary(Op::Cos, alpha);
  ValueId t = b.div(b.unary(Op::Sin, alpha),
                    guardDen(b, land(b, use, b.unary(Op::Not, absLt(b, c, kEps))), c));
  ValueId small = absLt(b, t, kEps);
  ValueId g = b.select(small, b.constant(std::numeric_limits<double>::infinity()),
                       b.div(b.constant(1.0), guardDen(b, b.unary(Op::Not, small), t)));
  return {t, g};
}

// The band approach shared by both operations: in the strip |y - x| <= R, root of
// 2 d^2 + b d + c = 0 (sgn = +1 union: -root, -1 intersection: +root), 0 if no root.
ValueId strip(Builder& b, ValueId x, ValueId y, ValueId R, bool uni, ValueId below, ValueId above) {
  ValueId two = b.constant(2.0), four = b.constant(4.0);
  ValueId fr = uni ? b.neg(b.mul(four, R)) : b.mul(four, R);
  ValueId bq = b.sub(b.add(b.mul(b.neg(two), x), fr), b.mul(two, y));
  ValueId xr = b.mul(b.mul(two, x), R), yr = b.mul(b.mul(two, y), R);
  ValueId c = b.add(b.add(b.mul(x, x), b.mul(y, y)), b.mul(R, R));
  c = uni ? b.add(b.add(c, xr), yr) : b.sub(b.sub(c, xr), yr);
  ValueId ds = b.sub(b.mul(bq, bq), b.mul(b.mul(four, two), c));
  ValueId root = sqrtPos(b, ds);
  ValueId d = b.div(uni ? b.sub(b.neg(bq), root) : b.add(b.neg(bq), root), b.mul(two, two));
  ValueId in = land(b, le(b, y, b.add(x, R)), ge(b, y, b.sub(x, R)));
  ValueId inVal = b.select(ge(b, ds, b.constant(0.0)), d, b.constant(0.0));
  ValueId outVal = b.select(lt(b, y, b.sub(x, R)), below,
                            b.select(gt(b, y, b.add(x, R)), above, b.constant(0.0)));
  return b.select(in, inVal, outVal);
}

// The unbounded angle approach: root of aa d^2 + bq d + c = 0 between the lines of angle
// alpha, else x (beyond g) or y (below g2). `flip` for y < 0 (the ratio test reverses).
ValueId angle(Builder& b, ValueId x, ValueId y, const Tan& tn, bool uni, ValueId use) {
  ValueId t = tn.t, two = b.constant(2.0), four = b.constant(4.0);
  ValueId aa, bq, c;
  if (uni) {
    aa = b.sub(b.add(b.mul(t, t), b.mul(two, t)), b.constant(1.0));
    bq = b.mul(b.mul(b.constant(-2.0), t), b.add(x, y));
    c = b.add(b.mul(x, x), b.mul(y, y));
  } else {
    aa = b.sub(b.sub(b.constant(1.0), b.mul(t, t)), b.mul(two, t));
    bq = b.mul(b.mul(two, t), b.add(x, y));
    c = b.sub(b.neg(b.mul(x, x)), b.mul(y, y));
  }
  ValueId ds = b.sub(b.mul(bq, bq), b.mul(b.mul(four, aa), c));
  ValueId nan = b.constant(std::numeric_limits<double>::quiet_NaN());
  ValueId gy = b.mul(tn.g, y), g2y = b.mul(t, y);
  // y > 0 (union, quadrant I): gt < g <=> x < g y; y < 0 (intersection, III): x > g y.
  ValueId ltG = uni ? lt(b, x, gy) : gt(b, x, gy);
  ValueId gtG2 = uni ? gt(b, x, g2y) : lt(b, x, g2y);
  ValueId inside = land(b, ltG, gtG2);
  ValueId root =
      b.div(b.sub(b.neg(bq), sqrtPos(b, ds)), guardDen(b, land(b, use, inside), b.mul(two, aa)));
  root = b.select(lt(b, ds, b.constant(0.0)), nan, root);
  ValueId geG = b.unary(Op::Not, ltG), leG2 = b.unary(Op::Not, gtG2);
  return b.select(inside, root, b.select(geG, x, b.select(leG2, y, b.constant(0.0))));
}

ValueId sardef(Builder& b, ValueId x, ValueId y, ValueId R, ValueId alpha, bool uni) {
  ValueId zero = b.constant(0.0);
  ValueId x0 = absLt(b, x, 1e-7), y0 = absLt(b, y, 1e-7);
  ValueId xp = gt(b, x, zero), xn = lt(b, x, zero), yp = gt(b, y, zero), yn = lt(b, y, zero);
  ValueId q1 = land(b, xp, yp), q3 = land(b, xn, yn);
  ValueId both = land(b, b.unary(Op::Not, x0), b.unary(Op::Not, y0));
  ValueId sR = b.unary(Op::Sqrt, b.select(land(b, both, uni ? q3 : q1), R, b.constant(1.0)));
  ValueId R4 = guardDen(b, land(b, both, uni ? q3 : q1), b.mul(b.constant(4.0), R));
  ValueId two = b.constant(2.0);
  ValueId bounded;  // the quadrant with the bounded (quartic / strip) approach
  {
    ValueId xx = b.div(b.mul(x, x), R4), yy = b.div(b.mul(y, y), R4);
    ValueId c0 = b.neg(b.add(b.mul(x, x), b.mul(y, y)));
    ValueId c3 = b.mul(b.constant(-4.0), sR), c2 = b.mul(b.constant(-4.0), R);
    ValueId c1 = b.mul(b.mul(b.constant(4.0), b.add(x, y)), sR);
    if (uni) {
      xx = b.neg(xx);
      yy = b.neg(yy);
      c1 = b.neg(c1);
    }
    ValueId m = quarticRoot1(b, c3, c2, c1, c0, both);
    ValueId quart = uni ? b.neg(b.mul(m, m)) : b.mul(m, m);
    ValueId angleIn, outer;
    if (uni) {  // quadrant III
      angleIn = land(b, le(b, x, yy), le(b, y, xx));
      outer = b.select(gt(b, y, xx), y, b.select(lt(b, yy, x), x, b.constant(0.0)));
      ValueId lim2 = b.add(b.sq(b.add(x, b.mul(two, R))), b.sq(b.add(y, b.mul(two, R))));
      ValueId near = lor(
          b, lor(b, ge(b, x, b.neg(R)), ge(b, y, b.neg(R))),
          land(b,
               land(b, ge(b, x, b.mul(b.constant(-2.0), R)), ge(b, y, b.mul(b.constant(-2.0), R))),
               ge(b, lim2, b.mul(R, R))));
      bounded = b.select(near, b.select(angleIn, quart, outer), strip(b, x, y, R, true, x, y));
    } else {  // quadrant I
      angleIn = land(b, le(b, xx, y), le(b, yy, x));
      outer = b.select(gt(b, xx, y), y, b.select(gt(b, yy, x), x, b.constant(0.0)));
      ValueId lim = b.add(b.sq(b.sub(x, b.mul(two, R))), b.sq(b.sub(y, b.mul(two, R))));
      ValueId near = lor(b, lor(b, le(b, x, R), le(b, y, R)),
                         land(b, land(b, le(b, x, b.mul(two, R)), le(b, y, b.mul(two, R))),
                              ge(b, lim, b.mul(R, R))));
      bounded = b.select(near, b.select(angleIn, quart, outer), strip(b, x, y, R, false, y, x));
    }
  }
  ValueId unb = angle(b, x, y, tangent(b, alpha, land(b, both, uni ? q1 : q3)), uni,
                      land(b, both, uni ? q1 : q3));
  ValueId general;
  if (uni)
    general =
        b.select(land(b, yp, xn), y,
                 b.select(land(b, xp, yn), x, b.select(q1, unb, b.select(q3, bounded, zero))));
  else
    general =
        b.select(land(b, xn, yp), x,
                 b.select(land(b, yn, xp), y, b.select(q1, bounded, b.select(q3, unb, zero))));
  ValueId r = b.select(both, general, zero);
  // the axis cases, tested in the C order (last test outermost here)
  if (uni) {
    r = b.select(land(b, y0, xn), zero, r);
    r = b.select(land(b, y0, xp), x, r);
    r = b.select(land(b, x0, yn), zero, r);
    r = b.select(land(b, x0, yp), y, r);
  } else {
    r = b.select(land(b, x0, yn), y, r);
    r = b.select(land(b, x0, yp), zero, r);
    r = b.select(land(b, y0, xn), x, r);
    r = b.select(land(b, y0, xp), zero, r);
  }
  return b.select(land(b, x0, y0), zero, r);
}

HF_LIB_FN(dUni, "hfDUni") { return sardef(b, k.real(0), k.real(1), k.real(2), k.real(3), true); }
HF_LIB_FN(dInt, "hfDInt") { return sardef(b, k.real(0), k.real(1), k.real(2), k.real(3), false); }
HF_LIB_FN(dSub, "hfDSub") {
  return sardef(b, k.real(0), b.neg(k.real(1)), k.real(2), k.real(3), false);
}

}  // namespace

void addSardf(Table& t) {
  t.push_back({"hfduni", {R, R, R, R}, dUni});
  t.push_back({"hfdint", {R, R, R, R}, dInt});
  t.push_back({"hfdsub", {R, R, R, R}, dSub});
}

}  // namespace hfc::lib
