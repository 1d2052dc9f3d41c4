// hfLib colour maps and colour-space helpers: hfA_LookUpTable and hfA_SmoothLookUpTable
// (first interval map[i] <= t < map[i+1] wins, as the C loop's break), hfA_CheckerBoard,
// hfA_RGBToHSV and hfA_HSVToRGB (the hue wrap loops as IR loops), hfA_Spline (Catmull-Rom),
// and the procedural patterns hfA_Circles and hfA_Crackles (deterministic: Gardner noise).
#include <cmath>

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
  ValueId g = b.select(lt120, b.div(h, c60),
                       b.select(lt240, b.div(b.sub(b.constant(240.0), h), c60), zero));
  ValueId bl = b.select(
      lt120, zero,
      b.select(lt240, b.div(b.sub(h, b.constant(120.0)), c60), b.div(b.sub(c360, h), c60)));
  ValueId rgb[3] = {r, g, bl};
  for (int i = 0; i < 3; ++i) {
    ValueId c = b.select(lt(b, rgb[i], one), rgb[i], one);
    k.setElem(1, i, b.mul(b.add(b.sub(one, s), b.mul(s, c)), v));
  }
  return k.c(1.0);
}

// Both patterns first write attrs[n_map] = 1.1 (as the C code; skipped when attrs has no
// such element, where the original writes past the array), then map the pattern value
// through the intervals map[i] <= v < map[i+1] (output unchanged when none matches).
void patternTable(Call& k, Builder& b, ValueId v, int out, int attrs, int map, bool firstWins) {
  int nMap = k.size(map), nOut = k.size(out);
  if (k.hasElem(attrs, nMap)) k.setElem(attrs, nMap, b.constant(1.1));
  std::vector<ValueId> res(nOut);
  for (int j = 0; j < nOut; ++j) res[j] = k.elem(out, j);
  for (int step = 0; step < nMap - 1; ++step) {
    int i = firstWins ? nMap - 2 - step : step;  // the last Select applied wins
    ValueId in = land(b, ge(b, v, k.elem(map, i)), lt(b, v, k.elem(map, i + 1)));
    for (int j = 0; j < nOut; ++j) res[j] = b.select(in, k.elem(attrs, nOut * i + j), res[j]);
  }
  for (int j = 0; j < nOut; ++j) k.setElem(out, j, res[j]);
}

// hfA_Circles(x, out, attrs, map): v = fmod(|x|, 1) (concentric shells about the origin).
HF_LIB_FN(circles, "hfA_Circles") {
  ValueId p[3];
  k.point(0, p);
  ValueId v = b.binary(Op::Fmod, b.unary(Op::Sqrt, sumSq3(b, p[0], p[1], p[2])), b.constant(1.0));
  patternTable(k, b, v, 1, 2, 3, true);
  return k.c(1.0);
}

// hfA_Crackles(x, out, freq, attrs, map): normalised Gardner noise of permuted coordinates
// with phase (|x|+|y|+|z|)/3, summed and passed through cycle(v) = (1 + sin(2 pi i/1000))/2,
// i = (int)(frac(v) * 1000). Every matching interval writes (no break in the C loop).
HF_LIB_FN(crackles, "hfA_Crackles") {
  ValueId p[3];
  k.point(0, p);
  ValueId freq = k.real(2);
  ValueId phase =
      b.div(sum3(b, b.unary(Op::Sqrt, b.mul(p[0], p[0])), b.unary(Op::Sqrt, b.mul(p[1], p[1])),
                 b.unary(Op::Sqrt, b.mul(p[2], p[2]))),
            b.constant(3.0));
  double c = 2.17 / 1.17, cmin = -c * c * c, cmax = -cmin;
  auto noise = [&](ValueId u, ValueId v, ValueId w) {
    ValueId q[3] = {u, v, w};
    ValueId ss = gardner(b, q, b.constant(1.0), freq, phase);
    ValueId n = b.div(b.sub(ss, b.constant(cmin)), b.constant(cmax - cmin));
    return b.add(b.constant(-1.0), b.mul(n, b.constant(2.0)));
  };
  ValueId sum = sum3(b, noise(p[0], p[0], p[2]), noise(p[1], p[1], p[0]), noise(p[2], p[2], p[1]));
  ValueId i = b.unary(Op::Trunc, b.mul(b.sub(sum, b.unary(Op::Floor, sum)), b.constant(1000.0)));
  ValueId v = b.div(b.add(b.constant(1.0),
                          b.unary(Op::Sin, b.div(b.mul(b.mul(i, b.constant(2.0)), b.constant(M_PI)),
                                                 b.constant(1000.0)))),
                    b.constant(2.0));
  patternTable(k, b, v, 1, 3, 4, false);
  return k.c(1.0);
}
// Catmull-Rom spline through colour knots: hfA_Spline(s, knots, x, xmin, xmax); N = size(s),
// knots hold size(knots)/N colours; the span is a run-time index (range-checked loads).
HF_LIB_FN(spline, "hfA_Spline") {
  static const double kCR[4][4] = {
      {-0.5, 1.5, -1.5, 0.5}, {1.0, -2.5, 2.0, -0.5}, {-0.5, 0.0, 0.5, 0.0}, {0.0, 1.0, 0.0, 0.0}};
  int n = k.size(0), count = n > 0 ? k.size(1) / n : 0, nspans = count - 3;
  ValueId t = b.div(b.sub(k.real(2), k.real(3)), b.sub(k.real(4), k.real(3)));
  ValueId below = lt(b, t, b.constant(0.0)), above = gt(b, t, b.constant(1.0));
  ValueId mid = b.unary(Op::Not, lor(b, below, above));
  ValueId xs = b.mul(t, b.constant(nspans));
  ValueId span = b.unary(Op::Trunc, xs);
  span = b.select(ge(b, span, b.constant(nspans)), b.constant(nspans - 3), span);
  ValueId u = b.sub(xs, span);
  ValueId safeSpan =
      b.select(mid, span, b.constant(0.0));  // loads stay in range off the middle branch
  for (int i = 0; i < n; ++i) {
    ValueId knot[4];
    for (int j = 0; j < 4; ++j)
      knot[j] =
          k.elemAt(1, b.add(b.mul(b.add(safeSpan, b.constant(j)), b.constant(n)), b.constant(i)));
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
