// hfLib colour maps and colour-space helpers: hfA_LookUpTable and hfA_SmoothLookUpTable
// (first interval map[i] <= t < map[i+1] wins, as the C loop's break), hfA_CheckerBoard,
// hfA_RGBToHSV and hfA_HSVToRGB (the hue wrap loops as IR loops), hfA_Spline (Catmull-Rom).
// hfA_Circles and hfA_Crackles are not expanded yet (a compile error naming the function).
#include "hfc/lib/lib_util.h"

namespace hfc::lib {
namespace {

// Exact equality (C ==), unlike EqEps.
ValueId exactEq(Builder& b, ValueId x, ValueId y) { return land(b, ge(b, x, y), le(b, x, y)); }

// Shared by both look-up tables: args (t, out[], attrs[], map[]).
ValueId lookUp(Call& k, Builder& b, bool smooth) {
  ValueId t = k.real(0);
  int nOut = k.size(1), nMap = k.size(3);
  std::vector<ValueId> out(nOut);
  for (int j = 0; j < nOut; ++j) out[j] = k.elem(2, nOut * (nMap - 1) + j);  // none matched
  for (int i = nMap - 2; i >= 0; --i) {
    ValueId lo = k.elem(3, i), hi = k.elem(3, i + 1);
    ValueId in = land(b, ge(b, t, lo), lt(b, t, hi));
    ValueId l = kNoValue;
    if (smooth) l = b.div(b.sub(t, lo), guardDen(b, in, b.sub(hi, lo)));
    for (int j = 0; j < nOut; ++j) {
      ValueId v = k.elem(2, nOut * i + j);
      if (smooth)
        v = b.add(b.mul(b.sub(b.constant(1.0), l), v), b.mul(l, k.elem(2, nOut * (i + 1) + j)));
      out[j] = b.select(in, v, out[j]);
    }
  }
  ValueId below = lt(b, t, k.elem(3, 0));
  for (int j = 0; j < nOut; ++j) k.setElem(1, j, b.select(below, k.elem(2, j), out[j]));
  return k.c(1.0);
}
HF_LIB_FN(lookUpTable, "hfA_LookUpTable") { return lookUp(k, b, false); }
HF_LIB_FN(smoothLookUpTable, "hfA_SmoothLookUpTable") { return lookUp(k, b, true); }

// (x, block[3], gap[3], out[], cblock[], cgap[]): cell = floor(x/(gap+block)); out = cblock
// strictly inside the block part of the cell, else cgap; nothing when the colour arrays
// differ in size.
HF_LIB_FN(checkerBoard, "hfA_CheckerBoard") {
  int n1 = k.size(4), n2 = k.size(5);
  if (n1 != n2) return k.c(1.0);
  ValueId inside = kNoValue;
  for (int i = 0; i < 3; ++i) {
    ValueId x = k.elem(0, i), period = b.add(k.elem(2, i), k.elem(1, i));
    ValueId lo = b.mul(period, b.unary(Op::Floor, b.div(x, period)));
    ValueId hi = b.add(lo, k.elem(1, i));
    ValueId in = land(b, gt(b, x, lo), lt(b, x, hi));
    inside = inside == kNoValue ? in : land(b, inside, in);
  }
  for (int i = 0; i < n1; ++i) k.setElem(3, i, b.select(inside, k.elem(4, i), k.elem(5, i)));
  return k.c(1.0);
}

HF_LIB_FN(rgbToHsv, "hfA_RGBToHSV") {
  ValueId r = k.elem(0, 0), g = k.elem(0, 1), bl = k.elem(0, 2);
  ValueId mn = b.binary(Op::Min, r, b.binary(Op::Min, g, bl));
  ValueId mx = b.binary(Op::Max, r, b.binary(Op::Max, g, bl));
  ValueId delta = b.sub(mx, mn);
  ValueId zero = b.constant(0.0);
  ValueId sPos = gt(b, mx, zero);
  ValueId s = b.select(sPos, b.div(delta, guardDen(b, sPos, mx)), zero);
  ValueId dPos = gt(b, delta, zero);
  ValueId dd = guardDen(b, dPos, delta);
  ValueId h = zero;
  auto notEq = [&](ValueId x, ValueId y) { return b.unary(Op::Not, exactEq(b, x, y)); };
  h = b.select(land(b, exactEq(b, mx, r), notEq(mx, g)), b.add(h, b.div(b.sub(g, bl), dd)), h);
  h = b.select(land(b, exactEq(b, mx, g), notEq(mx, bl)),
               b.add(h, b.add(b.constant(2.0), b.div(b.sub(bl, r), dd))), h);
  h = b.select(land(b, exactEq(b, mx, bl), notEq(mx, r)),
               b.add(h, b.add(b.constant(4.0), b.div(b.sub(r, g), dd))), h);
  h = b.select(dPos, b.mul(h, b.constant(60.0)), zero);
  k.setElem(1, 0, h);
  k.setElem(1, 1, s);
  k.setElem(1, 2, mx);
  return k.c(1.0);
}

HF_LIB_FN(hsvToRgb, "hfA_HSVToRGB") {
  ValueId s = k.elem(0, 1), v = k.elem(0, 2);
  int hSlot = b.newSlot("hfa_hsvtorgb.h");
  b.store(hSlot, k.elem(0, 0));
  ValueId c360 = b.constant(360.0);
  b.beginLoop(b.program().loopCap);
  b.loopTest(lt(b, b.load(hSlot), b.constant(0.0)));
  b.store(hSlot, b.add(b.load(hSlot), c360));
  b.endLoop();
  b.beginLoop(b.program().loopCap);
  b.loopTest(gt(b, b.load(hSlot), c360));
  b.store(hSlot, b.sub(b.load(hSlot), c360));
  b.endLoop();
  ValueId h = b.load(hSlot);
  ValueId c60 = b.constant(60.0), zero = b.constant(0.0), one = b.constant(1.0);
  ValueId lt120 = lt(b, h, b.constant(120.0)), lt240 = lt(b, h, b.constant(240.0));
  ValueId r = b.select(lt120, b.div(b.sub(b.constant(120.0), h), c60),
                       b.select(lt240, zero, b.div(b.sub(h, b.constant(240.0)), c60)));
  ValueId g = b.select(lt120, b.div(h, c60), b.select(lt240, b.div(b.sub(b.constant(240.0), h), c60), zero));
  ValueId bl = b.select(lt120, zero,
                        b.select(lt240, b.div(b.sub(h, b.constant(120.0)), c60), b.div(b.sub(c360, h), c60)));
  ValueId rgb[3] = {r, g, bl};
  for (int i = 0; i < 3; ++i) {
    ValueId c = b.select(lt(b, rgb[i], one), rgb[i], one);
    k.setElem(1, i, b.mul(b.add(b.sub(one, s), b.mul(s, c)), v));
  }
  return k.c(1.0);
}

HF_LIB_FN(circles, "hfA_Circles") { return notImplemented(k); }
HF_LIB_FN(crackles, "hfA_Crackles") { return notImplemented(k); }
// Catmull-Rom spline through colour knots: hfA_Spline(s, knots, x, xmin, xmax); N = size(s),
// knots hold size(knots)/N colours; the span is a run-time index (range-checked loads).
HF_LIB_FN(spline, "hfA_Spline") {
  static const double kCR[4][4] = {{-0.5, 1.5, -1.5, 0.5}, {1.0, -2.5, 2.0, -0.5}, {-0.5, 0.0, 0.5, 0.0}, {0.0, 1.0, 0.0, 0.0}};
  int n = k.size(0), count = n > 0 ? k.size(1) / n : 0, nspans = count - 3;
  ValueId t = b.div(b.sub(k.real(2), k.real(3)), b.sub(k.real(4), k.real(3)));
  ValueId below = lt(b, t, b.constant(0.0)), above = gt(b, t, b.constant(1.0));
  ValueId mid = b.unary(Op::Not, lor(b, below, above));
  ValueId xs = b.mul(t, b.constant(nspans));
  ValueId span = b.unary(Op::Trunc, xs);
  span = b.select(ge(b, span, b.constant(nspans)), b.constant(nspans - 3), span);
  ValueId u = b.sub(xs, span);
  ValueId safeSpan = b.select(mid, span, b.constant(0.0));  // loads stay in range off the middle branch
  for (int i = 0; i < n; ++i) {
    ValueId knot[4];
    for (int j = 0; j < 4; ++j)
      knot[j] = k.elemAt(1, b.add(b.mul(b.add(safeSpan, b.constant(j)), b.constant(n)), b.constant(i)));
    ValueId c[4];
    for (int r = 0; r < 4; ++r) {
      ValueId sum = b.mul(b.constant(kCR[r][0]), knot[0]);
      for (int j = 1; j < 4; ++j) sum = b.add(sum, b.mul(b.constant(kCR[r][j]), knot[j]));
      c[r] = sum;  // c3, c2, c1, c0
    }
    ValueId v = b.add(b.mul(b.add(b.mul(b.add(b.mul(c[0], u), c[1]), u), c[2]), u), c[3]);
    ValueId first = k.elem(1, i), last = k.elem(1, (count - 1) * n + i);
    k.setElem(0, i, b.select(below, first, b.select(above, last, v)));
  }
  return k.c(1.0);
}

}  // namespace

void addColourMaps(Table& t) {
  t.push_back({"hfa_checkerboard", {A, A, A, A, A, A}, checkerBoard});
  t.push_back({"hfa_circles", {A, A, A, A}, circles});
  t.push_back({"hfa_crackles", {A, A, R, A, A}, crackles});
  t.push_back({"hfa_lookuptable", {R, A, A, A}, lookUpTable});
  t.push_back({"hfa_smoothlookuptable", {R, A, A, A}, smoothLookUpTable});
  t.push_back({"hfa_spline", {A, A, R, R, R}, spline});
  t.push_back({"hfa_rgbtohsv", {A, A}, rgbToHsv});
  t.push_back({"hfa_hsvtorgb", {A, A}, hsvToRgb});
}

}  // namespace hfc::lib
