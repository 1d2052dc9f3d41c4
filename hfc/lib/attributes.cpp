// hfLib attribute functions hfA_* (hflib.md §4): colour/attribute setters, the attribute
// union, interpolation, the wave and the small toolbox helpers (clamp, floor, pulse, step,
// smooth step, modulo). Conditional writes into arrays are branch-free: each slot is
// rewritten with Select(cond, new, old).
#include "hfc/lib/lib_util.h"

namespace hfc::lib {
namespace {

void condStore(Call& k, Builder& b, int arr, int i, ValueId cond, ValueId v) {
  if (!k.hasElem(arr, i)) {
    k.setElem(arr, i, v);  // reports the error
    return;
  }
  k.setElem(arr, i, b.select(cond, v, k.elem(arr, i)));
}

HF_LIB_FN(setColor, "hfA_SetColor") {
  ValueId on = ge(b, k.real(0), b.constant(0.0));
  for (int i = 0; i < 3; ++i) condStore(k, b, 1, i, on, k.real(2 + i));
  return k.c(1.0);
}

HF_LIB_FN(setAttributes, "hfA_SetAttributes") {
  ValueId on = ge(b, k.real(0), b.constant(0.0));
  int n = std::min(k.size(1), k.size(2));
  for (int i = 0; i < n; ++i) condStore(k, b, 1, i, on, k.elem(2, i));
  return k.c(1.0);
}

// Returns R_or(f1, f2); when it is > -EPS, out = c1 / c2 by the sign pattern, else by op.
HF_LIB_FN(aUnion, "hfA_Union") {
  ValueId f1 = k.real(0), f2 = k.real(1);
  ValueId u = b.add(b.add(f1, f2), b.unary(Op::Sqrt, b.add(b.mul(f1, f1), b.mul(f2, f2))));
  ValueId zero = b.constant(0.0);
  ValueId on = gt(b, u, b.constant(-kEps));
  ValueId only1 = land(b, ge(b, f1, zero), lt(b, f2, zero));
  ValueId only2 = land(b, ge(b, f2, zero), lt(b, f1, zero));
  ValueId op = b.unary(Op::Trunc, k.real(5));
  auto isOp = [&](double v) { return b.binary(Op::EqEps, op, b.constant(v)); };
  int n = k.size(2);
  for (int i = 0; i < n; ++i) {
    ValueId old = k.elem(2, i), c1 = k.elem(3, i), c2 = k.elem(4, i);
    ValueId byOp = b.select(
        isOp(0), c1,
        b.select(isOp(1), c2,
                 b.select(isOp(2), b.add(c1, c2),
                          b.select(isOp(3), b.select(gt(b, c1, c2), c2, c1),
                                   b.select(isOp(4), b.select(gt(b, c1, c2), c1, c2), old)))));
    ValueId v = b.select(only1, c1, b.select(only2, c2, byOp));
    k.setElem(2, i, b.select(on, v, old));
  }
  return u;
}

// t = (f - fmin)/(fmax - fmin); s = s1 (t<0), s2 (t>1), else (1-t) s1 + t s2; returns t.
HF_LIB_FN(lerp, "hfA_Lerp") {
  ValueId t = b.div(b.sub(k.real(3), k.real(4)), b.sub(k.real(5), k.real(4)));
  ValueId below = lt(b, t, b.constant(0.0)), above = gt(b, t, b.constant(1.0));
  int n = k.size(0);
  for (int i = 0; i < n; ++i) {
    ValueId s1 = k.elem(1, i), s2 = k.elem(2, i);
    ValueId mix = b.add(b.mul(b.sub(b.constant(1.0), t), s1), b.mul(t, s2));
    k.setElem(0, i, b.select(below, s1, b.select(above, s2, mix)));
  }
  return t;
}

// c = (1 + sin(freq x))/2; c |b1 - b2| + min(b1, b2).
HF_LIB_FN(wave, "hfA_Wave") {
  ValueId c =
      b.div(b.add(b.constant(1.0), b.unary(Op::Sin, b.mul(k.real(3), k.real(0)))), b.constant(2.0));
  ValueId b1 = k.real(1), b2 = k.real(2);
  return b.add(b.mul(c, b.unary(Op::Abs, b.sub(b1, b2))), b.binary(Op::Min, b1, b2));
}

HF_LIB_FN(clamp, "hfA_Clamp") {
  ValueId f = k.real(0), a = k.real(1), hi = k.real(2);
  return b.select(lt(b, f, a), a, b.select(gt(b, f, hi), hi, f));
}
HF_LIB_FN(aFloor, "hfA_Floor") { return b.unary(Op::Trunc, k.real(0)); }
// hfA_Pulse(f, b, a): 1 if a <= f <= b (the second argument is the upper bound).
HF_LIB_FN(pulse, "hfA_Pulse") {
  ValueId f = k.real(0), hi = k.real(1), lo = k.real(2);
  ValueId out = lor(b, lt(b, f, lo), gt(b, f, hi));
  return b.select(out, b.constant(0.0), b.constant(1.0));
}
HF_LIB_FN(step, "hfA_Step") {
  return b.select(lt(b, k.real(0), k.real(1)), b.constant(0.0), b.constant(1.0));
}
// Registered with 6 arguments; only the last three (f, a, b) are used.
HF_LIB_FN(smoothStep, "hfA_SmoothStep") {
  ValueId f = k.real(3), lo = k.real(4), hi = k.real(5);
  ValueId above = gt(b, f, hi), below = lt(b, f, lo);
  ValueId mid = b.unary(Op::Not, lor(b, above, below));
  ValueId t = b.div(b.sub(f, lo), guardDen(b, mid, b.sub(hi, lo)));
  ValueId s = b.mul(b.mul(t, t), b.sub(b.constant(3.0), b.mul(b.constant(2.0), t)));
  return b.select(above, b.constant(1.0), b.select(below, b.constant(0.0), s));
}
// a - (int)(a/b) b, plus b if negative.
HF_LIB_FN(modulo, "hfA_Modulo") {
  ValueId a = k.real(0), m = k.real(1);
  ValueId r = b.sub(a, b.mul(b.unary(Op::Trunc, b.div(a, m)), m));
  return b.select(lt(b, r, b.constant(0.0)), b.add(r, m), r);
}

}  // namespace

void addAttributes(Table& t) {
  t.push_back({"hfa_setcolor", {R, A, R, R, R}, setColor});
  t.push_back({"hfa_setattributes", {R, A, A}, setAttributes});
  t.push_back({"hfa_union", {R, R, A, A, A, R}, aUnion});
  t.push_back({"hfa_lerp", {A, A, A, R, R, R}, lerp});
  t.push_back({"hfa_cerp", {A, A, A, R, R, R}, lerp});  // registered to the same C function
  t.push_back({"hfa_wave", {R, R, R, R}, wave});
  t.push_back({"hfa_clamp", {R, R, R}, clamp});
  t.push_back({"hfa_floor", {R}, aFloor});
  t.push_back({"hfa_pulse", {R, R, R}, pulse});
  t.push_back({"hfa_step", {R, R}, step});
  t.push_back({"hfa_smoothstep", {R, R, R, R, R, R}, smoothStep});
  t.push_back({"hfa_modulo", {R, R}, modulo});
}

}  // namespace hfc::lib
