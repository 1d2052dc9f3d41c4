// hfLib operations on function values (hflib.md §2): the displacement blends (sum of
// squares in the displacement, as the C code computes), the SARDF rounded blends
// hfDBlendUni/hfDBlendInt, and hfSawtooth (a run-time bounded IR loop over its terms).
#include <cmath>

#include "hfc/lib/lib_util.h"

namespace hfc::lib {
namespace {

// a0 / (1 + (f1/a1)^2 + (f2/a2)^2)
ValueId displacement(Call& k, Builder& b) {
  ValueId f1 = k.real(0), f2 = k.real(1);
  ValueId den =
      b.add(b.add(b.constant(1.0), b.sq(b.div(f1, k.real(3)))), b.sq(b.div(f2, k.real(4))));
  return b.div(k.real(2), den);
}
// The R-function part is the ROr / RAnd op (same formula, same rounding), so that the interval
// evaluator bounds it as the monotone function it is instead of term by term (which loses
// everything to cancellation when one argument is large).
HF_LIB_FN(blendUni, "hfBlendUni") {
  return b.add(rUni(b, k.real(0), k.real(1)), displacement(k, b));
}
HF_LIB_FN(blendInt, "hfBlendInt") {
  return b.add(rInt(b, k.real(0), k.real(1)), displacement(k, b));
}

// Inside the band |f2 - f1| <= r: root of 2d^2 + b d + c = 0 (0 if the discriminant is
// negative); outside: the larger (union) or smaller (intersection) argument.
ValueId dblend(Call& k, Builder& b, bool uni) {
  ValueId xt = k.real(0), yt = k.real(1), r = k.real(2);
  ValueId two = b.constant(2.0), four = b.constant(4.0);
  ValueId inBand = land(b, le(b, yt, b.add(xt, r)), ge(b, yt, b.sub(xt, r)));
  ValueId bb, cc;
  bb = b.sub(b.sub(b.mul(b.neg(two), xt), uni ? b.mul(four, r) : b.neg(b.mul(four, r))),
             b.mul(two, yt));
  ValueId r2 = b.mul(r, r);
  ValueId xr = b.mul(b.mul(two, xt), r), yr = b.mul(b.mul(two, yt), r);
  cc = b.add(b.add(b.mul(xt, xt), b.mul(yt, yt)), r2);
  cc = uni ? b.add(b.add(cc, xr), yr) : b.sub(b.sub(cc, xr), yr);
  ValueId ds = b.sub(b.mul(bb, bb), b.mul(b.mul(four, two), cc));
  ValueId dsOk = ge(b, ds, b.constant(0.0));
  ValueId root = b.unary(Op::Sqrt, b.select(dsOk, ds, b.constant(0.0)));
  ValueId num = uni ? b.sub(b.neg(bb), root) : b.add(b.neg(bb), root);
  ValueId band = b.select(dsOk, b.div(num, b.mul(two, two)), b.constant(0.0));
  ValueId outside;
  if (uni)  // yt < xt - r -> xt; yt > xt + r -> yt
    outside = b.select(lt(b, yt, b.sub(xt, r)), xt, yt);
  else  // yt < xt - r -> yt; yt > xt + r -> xt
    outside = b.select(lt(b, yt, b.sub(xt, r)), yt, xt);
  return b.select(inBand, band, outside);
}
HF_LIB_FN(dblendUni, "hfDBlendUni") { return dblend(k, b, true); }
HF_LIB_FN(dblendInt, "hfDBlendInt") { return dblend(k, b, false); }

// n <= 1: 0; else (2/(a pi)) (0.5 - sum_{i=1}^{n-1} sin(2 pi i f t)/i), n truncated to int.
HF_LIB_FN(sawtooth, "hfSawtooth") {
  ValueId t = k.real(0), n = b.unary(Op::Trunc, k.real(1)), a = k.real(2), f = k.real(3);
  int sumSlot = b.newSlot("hfsawtooth.sum");
  int iSlot = b.newSlot("hfsawtooth.i");
  b.store(sumSlot, b.constant(0.5));
  b.store(iSlot, b.constant(1.0));
  b.beginLoop(b.program().loopCap);
  {
    ValueId i = b.load(iSlot);
    b.loopTest(lt(b, i, n));
    ValueId arg = b.mul(b.mul(b.mul(b.constant(2.0 * M_PI), i), f), t);
    ValueId term = b.div(b.unary(Op::Sin, arg), i);
    b.store(sumSlot, b.sub(b.load(sumSlot), term));
    b.store(iSlot, b.add(i, b.constant(1.0)));
  }
  b.endLoop();
  ValueId big = gt(b, n, b.constant(1.0));
  ValueId scale = b.div(b.constant(2.0), b.mul(guardDen(b, big, a), b.constant(M_PI)));
  ValueId v = b.mul(b.load(sumSlot), scale);
  return b.select(big, v, b.constant(0.0));
}

}  // namespace

void addOperations(Table& t) {
  t.push_back({"hfblenduni", {R, R, R, R, R}, blendUni});
  t.push_back({"hfblendint", {R, R, R, R, R}, blendInt});
  t.push_back({"hfdblenduni", {R, R, R}, dblendUni});
  t.push_back({"hfdblendint", {R, R, R}, dblendInt});
  t.push_back({"hfsawtooth", {R, R, R, R}, sawtooth});
}

}  // namespace hfc::lib
