// Sound interval enclosures of the pure ops (see interval_math.h for the conventions).
#include "hfc/eval/interval_math.h"

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cstdint>

namespace hfc::iv {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kUlp = DBL_EPSILON;  // relative spacing 2^-52

// Relative widening by k ulps (plus the smallest subnormal, for results near zero).
I widenRel(double lo, double hi, double k) {
  double dl = std::fabs(lo) * k * kUlp + DBL_TRUE_MIN;
  double dh = std::fabs(hi) * k * kUlp + DBL_TRUE_MIN;
  return fix(down(lo - dl), up(hi + dh));
}

bool anyEmpty(const I& a, const I& b) { return isEmpty(a) || isEmpty(b); }

// Is some x = base + k*period (k integer) within [lo - m, hi + m]?
bool containsPeriodic(double lo, double hi, double base, double period) {
  double m = 1e-9 * std::max(1.0, std::max(std::fabs(lo), std::fabs(hi)));
  double k0 = std::floor((lo - base) / period);
  for (int j = -1; j <= 2; ++j) {
    double x = base + (k0 + j) * period;
    if (x >= lo - m && x <= hi + m) return true;
  }
  return false;
}

I monotone(double (*f)(double), const I& a, bool increasing) {
  if (isEmpty(a)) return empty();
  double l = f(a.lo), h = f(a.hi);
  return increasing ? widen2(l, h) : widen2(h, l);
}

// f(a,b) with f increasing in a and in b (sa, sb = +1) or decreasing (-1): ROr, RAnd, RSub.
//
// Rounding bound relative to the result. hfROr/hfRAnd evaluate s + r (s = a + b >= 0 for the
// union, r = sqrt(a^2 + b^2)) or +-2ab / (r -+ s): sums of terms of one sign and products, no
// cancellation, so in double every value they return is within 2.6 ulp (2^-52) of the exact
// R-function (u = 2^-53: s and r within 1 u and 2 u, the sum 3 u in all; the quotient 1 u + 3 u + 1
// u), at the corner as at every point of the box. With f monotone, the computed values over the box
// lie within 2.6 ulp of the exact corner values, which lie within 2.6 ulp of the computed corners:
// 8 ulp of the corner values covers both. That holds while no intermediate overflows (|a|, |b| <=
// 1e150: squares and products below 1e301) or underflows; an underflow changes a value by at most
// about 1e-150 where an operand is below 1e-150 (the result is then below a few times 1e-150
// itself), so 1e-140 absolute covers it. Past 1e150 the bound is absolute in the operands' size. A
// bound in the operands' size alone straddled 0 wherever the R-function's value is far below its
// operands' (values of 1e41 whose union is -5e21).
template <class F>
I rfunction(const I& a, const I& b, F f, int sb) {
  if (anyEmpty(a, b)) return empty();
  double lo = f(a.lo, sb > 0 ? b.lo : b.hi), hi = f(a.hi, sb > 0 ? b.hi : b.lo);
  double am = std::max(std::fabs(a.lo), std::fabs(a.hi)),
         bm = std::max(std::fabs(b.lo), std::fabs(b.hi));
  if (std::max(am, bm) <= 1e150) {
    constexpr double kUnderflow = 1e-140;
    return widenAbs(lo - 8 * kUlp * std::fabs(lo), hi + 8 * kUlp * std::fabs(hi), kUnderflow);
  }
  double err = 8 * kUlp * (am + bm + std::sqrt(am * am + bm * bm));
  if (!std::isfinite(err)) return entire();
  return widenAbs(lo, hi, err);
}

// Pieces of a away from the zero band (-EPS, EPS).
I negPiece(const I& a) { return intersect(a, -kInf, -kEps); }
I posPiece(const I& a) { return intersect(a, kEps, kInf); }
bool meetsZeroBand(const I& a) { return !isEmpty(a) && a.lo < kEps && a.hi > -kEps; }

I reciprocal(const I& q) {  // q does not contain 0
  if (isEmpty(q)) return empty();
  return widen1(1.0 / q.hi, 1.0 / q.lo);
}

// Directed rounding from round-to-nearest and the rounding error (TwoSum for sums; for
// products and quotients an exactness test on short mantissas): a result that is exact stays
// exact (loop counters and integer arithmetic stay points).
// dir = -1: a lower bound of the exact value; +1: an upper bound.
double roundDir(double r, double err, int dir) {
  if (err == 0) return r;
  if (dir < 0) return err < 0 ? down(r) : r;
  return err > 0 ? up(r) : r;
}
double nonFinite(double r, bool finiteOperands, int dir) {
  if (std::isnan(r)) return dir < 0 ? -kInf : kInf;
  return finiteOperands ? (dir < 0 ? down(r) : up(r)) : r;  // overflow: DBL_MAX bound
}
double addDir(double a, double b, int dir) {
  double s = a + b;
  if (!std::isfinite(s)) return nonFinite(s, std::isfinite(a) && std::isfinite(b), dir);
  double bb = s - a;
  double e = (a - (s - bb)) + (b - bb);
  return roundDir(s, e, dir);
}
// True when x has at most 26 significant bits (the product of two such is exact).
inline bool shortMantissa(double x) {
  return (std::bit_cast<uint64_t>(x) & ((uint64_t(1) << 27) - 1)) == 0;
}
double mulDir(double a, double b, int dir) {
  double p = a * b;
  if (std::isnan(p)) return 0.0;  // 0 * inf inside an enclosure: the product is 0
  if (!std::isfinite(p)) return nonFinite(p, std::isfinite(a) && std::isfinite(b), dir);
  if (a == 0 || b == 0) return p;
  // Exact when both factors are short and the product is normal; else one ulp outward.
  if (shortMantissa(a) && shortMantissa(b) && std::fabs(p) >= DBL_MIN) return p;
  return dir < 0 ? down(p) : up(p);
}
double divDir(double a, double b, int dir) {
  double q = a / b;
  if (std::isnan(q)) return dir < 0 ? -kInf : kInf;
  if (!std::isfinite(q) || !std::isfinite(a) || !std::isfinite(b)) return dir < 0 ? down(q) : up(q);
  if (a == 0) return q;
  // Exact when q*b (exact for short q and b) gives a back.
  if (shortMantissa(q) && shortMantissa(b) && std::fabs(q) >= DBL_MIN && q * b == a) return q;
  return dir < 0 ? down(q) : up(q);
}

}  // namespace

I add(const I& a, const I& b) {
  if (anyEmpty(a, b)) return empty();
  return {addDir(a.lo, b.lo, -1), addDir(a.hi, b.hi, 1)};
}

I sub(const I& a, const I& b) {
  if (anyEmpty(a, b)) return empty();
  return {addDir(a.lo, -b.hi, -1), addDir(a.hi, -b.lo, 1)};
}

I mul(const I& a, const I& b) {
  if (anyEmpty(a, b)) return empty();
  double lo = kInf, hi = -kInf;
  for (double x : {a.lo, a.hi})
    for (double y : {b.lo, b.hi}) {
      lo = std::min(lo, mulDir(x, y, -1));
      hi = std::max(hi, mulDir(x, y, 1));
    }
  return {lo, hi};
}

I div(const I& a, const I& b) {
  // Strict: |b| < EPS is an error, so only the pieces of b outside the band contribute.
  if (anyEmpty(a, b)) return empty();
  I r = empty();
  for (const I& piece : {negPiece(b), posPiece(b)}) {
    if (isEmpty(piece)) continue;
    double lo = kInf, hi = -kInf;
    for (double x : {a.lo, a.hi})
      for (double y : {piece.lo, piece.hi}) {
        if (std::isinf(x) && std::isinf(y)) return entire();
        lo = std::min(lo, divDir(x, y, -1));
        hi = std::max(hi, divDir(x, y, 1));
      }
    r = hull(r, I{lo, hi});
  }
  return r;
}

I powInt(const I& a, int n) {
  if (isEmpty(a)) return empty();
  if (n == 0) return point(1);
  if (n == 2) {  // a*a, one rounding: directed exactly
    double l2 = mulDir(a.lo, a.lo, -1), h2 = mulDir(a.hi, a.hi, -1);
    double L2 = mulDir(a.lo, a.lo, 1), H2 = mulDir(a.hi, a.hi, 1);
    if (a.lo >= 0) return {l2, H2};
    if (a.hi <= 0) return {h2, L2};
    return {0, std::max(L2, H2)};
  }
  double pl = std::pow(a.lo, n), ph = std::pow(a.hi, n);
  double k = n + 2.0;  // repeated multiplication: up to n roundings in the point evaluator
  if (n % 2 == 1) return widenRel(pl, ph, k);
  if (a.lo >= 0) return widenRel(pl, ph, k);
  if (a.hi <= 0) return widenRel(ph, pl, k);
  I r = widenRel(0, std::max(pl, ph), k);
  r.lo = 0;
  return r;
}

I pow(const I& a, const I& b) {
  if (anyEmpty(a, b)) return empty();
  I r = empty();
  // |base| < EPS: 0 when the exponent > EPS, an error otherwise.
  if (meetsZeroBand(a) && b.hi > kEps) r = point(0);
  const I pos = posPiece(a), neg = negPiece(a);
  if (b.lo == b.hi) {
    const double e = b.lo;
    if (hfPowIsIntegral(e)) {
      double n = hfRound(std::fabs(e));
      if (n > 1e9) return entire();
      for (const I& piece : {pos, neg}) {
        if (isEmpty(piece)) continue;
        I q = powInt(piece, static_cast<int>(n));
        r = hull(r, e < 0 ? reciprocal(q) : q);
      }
      return r;
    }
    if (!isEmpty(pos)) {  // negative bases: error
      double l = std::exp(e * std::log(pos.lo)), h = std::exp(e * std::log(pos.hi));
      double k = 4 + 2 * std::max(std::fabs(e * std::log(pos.lo)), std::fabs(e * std::log(pos.hi)));
      r = hull(r, e > 0 ? widenRel(l, h, k) : widenRel(h, l, k));
    }
    return r;
  }
  // Exponent interval: the integral branch uses a^floor(b), the real one a^b.
  if (!isEmpty(pos)) {
    // Exponents used: b itself (real branch) and the integers k whose band [k, k + EPS)
    // meets b (integral branch): t in [min(b.lo, kmin), b.hi].
    double kmin = b.lo - std::floor(b.lo) < kEps ? std::floor(b.lo) : std::ceil(b.lo);
    double tl = kmin <= b.hi ? std::min(b.lo, kmin) : b.lo, th = b.hi;
    double c[4] = {std::exp(tl * std::log(pos.lo)), std::exp(tl * std::log(pos.hi)),
                   std::exp(th * std::log(pos.lo)), std::exp(th * std::log(pos.hi))};
    double lg = std::max(std::fabs(std::log(pos.lo)), std::fabs(std::log(pos.hi)));
    double k = 4 + 2 * lg * std::max(std::fabs(tl), std::fabs(th)) +
               std::max(std::fabs(tl), std::fabs(th));
    r = hull(r, widenRel(*std::min_element(c, c + 4), *std::max_element(c, c + 4), k));
  }
  if (!isEmpty(neg)) {
    double k0 = std::floor(b.lo), k1 = std::floor(b.hi);
    if (k1 - k0 > 32) return entire();
    for (double k = k0; k <= k1; ++k) {
      // b in [k, k + EPS) for the integral branch; k may be excluded when b.lo > k + EPS.
      if (b.lo >= k + kEps) continue;
      if (std::fabs(k) > 1e9) return entire();
      I q = powInt(neg, static_cast<int>(std::fabs(k)));
      r = hull(r, k < 0 ? reciprocal(q) : q);
    }
  }
  return r;
}

I sqrt(const I& a) {
  if (isEmpty(a) || a.hi < 0) return empty();
  double lo = std::max(a.lo, 0.0);
  return {std::max(0.0, down(std::sqrt(lo))), up(std::sqrt(a.hi))};
}

I sin(const I& a) {
  if (isEmpty(a)) return empty();
  if (!std::isfinite(a.lo) || !std::isfinite(a.hi) || a.hi - a.lo >= 2 * kPi) return {-1, 1};
  double l = std::sin(a.lo), h = std::sin(a.hi);
  I r = widen2(std::min(l, h), std::max(l, h));
  if (containsPeriodic(a.lo, a.hi, kPi / 2, 2 * kPi)) r.hi = 1;
  if (containsPeriodic(a.lo, a.hi, -kPi / 2, 2 * kPi)) r.lo = -1;
  return {std::max(r.lo, -1.0), std::min(r.hi, 1.0)};
}

I cos(const I& a) {
  if (isEmpty(a)) return empty();
  if (!std::isfinite(a.lo) || !std::isfinite(a.hi) || a.hi - a.lo >= 2 * kPi) return {-1, 1};
  double l = std::cos(a.lo), h = std::cos(a.hi);
  I r = widen2(std::min(l, h), std::max(l, h));
  if (containsPeriodic(a.lo, a.hi, 0, 2 * kPi)) r.hi = 1;
  if (containsPeriodic(a.lo, a.hi, kPi, 2 * kPi)) r.lo = -1;
  return {std::max(r.lo, -1.0), std::min(r.hi, 1.0)};
}

I tan(const I& a) {
  if (isEmpty(a)) return empty();
  if (!std::isfinite(a.lo) || !std::isfinite(a.hi) || a.hi - a.lo >= kPi) return entire();
  if (containsPeriodic(a.lo, a.hi, kPi / 2, kPi)) return entire();
  return widen2(std::tan(a.lo), std::tan(a.hi));
}

I atan2(const I& y, const I& x) {
  if (anyEmpty(y, x)) return empty();
  // Box touching the origin or the branch cut (x < 0, y crossing 0): the whole range.
  if ((y.lo <= 0 && y.hi >= 0 && x.lo <= 0) || !std::isfinite(x.lo) || !std::isfinite(x.hi) ||
      !std::isfinite(y.lo) || !std::isfinite(y.hi))
    return widen2(-kPi, kPi);
  double c[4] = {std::atan2(y.lo, x.lo), std::atan2(y.lo, x.hi), std::atan2(y.hi, x.lo),
                 std::atan2(y.hi, x.hi)};
  return widen2(*std::min_element(c, c + 4), *std::max_element(c, c + 4));
}

I fmod(const I& a, const I& b) {
  if (anyEmpty(a, b)) return empty();
  if (b.lo == 0 && b.hi == 0) return empty();   // fmod(a, 0) is NaN everywhere: no value
  if (b.lo <= 0 && b.hi >= 0) return entire();  // fmod(a, 0) is NaN: not enclosable
  if (!std::isfinite(a.lo) || !std::isfinite(a.hi)) {
    double B = std::max(std::fabs(b.lo), std::fabs(b.hi));
    return {-B, B};
  }
  if (a.lo >= 0 || a.hi <= 0) {
    // fmod(a, b) = sign(a) * (|a| - k*|b|) with k = trunc(|a|/|b|): when k is the same over
    // the whole box, the result is that linear function (fmod itself is exact).
    I A = a.lo >= 0 ? a : I{-a.hi, -a.lo};
    double Bl = std::min(std::fabs(b.lo), std::fabs(b.hi)),
           Bh = std::max(std::fabs(b.lo), std::fabs(b.hi));
    double k0 = std::trunc(A.lo / Bh * (1 - 4 * kUlp)), k1 = std::trunc(A.hi / Bl * (1 + 4 * kUlp));
    if (k0 == k1 && k0 < 1e15) {
      I r = sub(A, mul(point(k0), I{Bl, Bh}));
      r.lo = std::max(r.lo, 0.0);
      r.hi = std::min(r.hi, Bh);
      return a.lo >= 0 ? r : I{-r.hi, -r.lo};
    }
  }
  double B = std::max(std::fabs(b.lo), std::fabs(b.hi));
  if (a.lo >= 0) return {0, std::min(a.hi, B)};
  if (a.hi <= 0) return {std::max(a.lo, -B), 0};
  return {std::max(a.lo, -B), std::min(a.hi, B)};
}

I frac(const I& a) {
  if (isEmpty(a)) return empty();
  if (std::isfinite(a.lo) && std::isfinite(a.hi) && hfTrunc(a.lo) == hfTrunc(a.hi))
    return {hfFrac(a.lo), hfFrac(a.hi)};
  if (a.lo >= 0) return {0, 1};
  if (a.hi <= 0) return {-1, 0};
  return {-1, 1};
}

namespace {
thread_local bool gOverflow = false;

I pureOpImpl(Op op, const I& a, const I& b, const I& c);

bool finiteOrEmpty(const I& v) {
  return isEmpty(v) || (std::isfinite(v.lo) && std::isfinite(v.hi));
}
}  // namespace

bool takeOverflow() {
  const bool o = gOverflow;
  gOverflow = false;
  return o;
}

I pureOp(Op op, const I& a, const I& b, const I& c) {
  const I r = pureOpImpl(op, a, b, c);
  if (!finiteOrEmpty(r) && op != Op::Tan && op != Op::Log && op != Op::Log10 && finiteOrEmpty(a) &&
      finiteOrEmpty(b) && finiteOrEmpty(c))
    gOverflow = true;
  return r;
}

namespace {
I pureOpImpl(Op op, const I& a, const I& b, const I& c) {
  switch (op) {
    case Op::Neg: return isEmpty(a) ? empty() : I{-a.hi, -a.lo};
    case Op::Add: return add(a, b);
    case Op::Sub: return sub(a, b);
    case Op::Mul: return mul(a, b);
    case Op::Div: return div(a, b);
    case Op::Pow: return pow(a, b);
    case Op::Square: return powInt(a, 2);
    case Op::Sqrt: return sqrt(a);
    case Op::Exp: {
      I r = monotone(std::exp, a, true);
      if (!isEmpty(r)) r.lo = std::max(r.lo, 0.0);
      return r;
    }
    case Op::Log:
    case Op::Log10: {
      if (isEmpty(a) || a.hi <= 0) return empty();
      double (*f)(double) = op == Op::Log ? static_cast<double (*)(double)>(std::log)
                                          : static_cast<double (*)(double)>(std::log10);
      I r = widen2(a.lo > 0 ? f(a.lo) : -kInf, f(a.hi));
      return r;
    }
    case Op::Sin: return sin(a);
    case Op::Cos: return cos(a);
    case Op::Tan: return tan(a);
    case Op::Asin:
    case Op::Acos: {
      I d = isEmpty(a) ? empty() : intersect(a, -1, 1);
      if (isEmpty(d)) return empty();
      if (op == Op::Asin) return monotone(std::asin, d, true);
      return monotone(std::acos, d, false);
    }
    case Op::Atan: return monotone(std::atan, a, true);
    case Op::Atan2: return atan2(a, b);
    case Op::Sinh: return monotone(std::sinh, a, true);
    case Op::Cosh: {
      if (isEmpty(a)) return empty();
      double l = std::cosh(a.lo), h = std::cosh(a.hi);
      if (a.lo <= 0 && a.hi >= 0) return {1, up2(std::max(l, h))};
      I r = widen2(std::min(l, h), std::max(l, h));
      r.lo = std::max(r.lo, 1.0);
      return r;
    }
    case Op::Tanh: {
      I r = monotone(std::tanh, a, true);
      if (isEmpty(r)) return r;
      return {std::max(r.lo, -1.0), std::min(r.hi, 1.0)};
    }
    case Op::Abs:
      if (isEmpty(a)) return empty();
      if (a.lo >= 0) return a;
      if (a.hi <= 0) return {-a.hi, -a.lo};
      return {0, std::max(-a.lo, a.hi)};
    case Op::Min:
      if (anyEmpty(a, b)) return empty();
      return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)};
    case Op::Max:
      if (anyEmpty(a, b)) return empty();
      return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)};
    case Op::Floor: return isEmpty(a) ? empty() : I{std::floor(a.lo), std::floor(a.hi)};
    case Op::Ceil: return isEmpty(a) ? empty() : I{std::ceil(a.lo), std::ceil(a.hi)};
    case Op::Trunc: return isEmpty(a) ? empty() : I{hfTrunc(a.lo), hfTrunc(a.hi)};
    case Op::Round: return isEmpty(a) ? empty() : I{hfRound(a.lo), hfRound(a.hi)};
    case Op::Frac: return frac(a);
    case Op::Fmod: return fmod(a, b);
    case Op::ROr: return rfunction(a, b, hfROr, 1);
    case Op::RAnd: return rfunction(a, b, hfRAnd, 1);
    case Op::RSub: return rfunction(a, b, hfRSub, -1);
    case Op::Lt:
    case Op::Gt: {
      const I& l = op == Op::Lt ? a : b;
      const I& r = op == Op::Lt ? b : a;
      if (anyEmpty(l, r)) return {0, 1};
      return boolI(l.hi < r.lo ? kTrue : (l.lo >= r.hi ? kFalse : kMaybe));
    }
    case Op::Le:
    case Op::Ge: {
      const I& l = op == Op::Le ? a : b;
      const I& r = op == Op::Le ? b : a;
      if (anyEmpty(l, r)) return {0, 1};
      return boolI(l.hi <= r.lo ? kTrue : (l.lo > r.hi ? kFalse : kMaybe));
    }
    case Op::EqEps:
    case Op::NeEps: {
      if (anyEmpty(a, b)) return {0, 1};
      I d = sub(a, b);
      Truth eq = (d.lo > -kEps && d.hi < kEps)
                     ? kTrue
                     : ((d.lo >= kEps || d.hi <= -kEps) ? kFalse : kMaybe);
      if (op == Op::NeEps && eq != kMaybe) eq = eq == kTrue ? kFalse : kTrue;
      return boolI(eq);
    }
    case Op::And: {
      Truth ta = truth(a), tb = truth(b);
      if (ta == kFalse || tb == kFalse) return point(0);
      return boolI(ta == kTrue && tb == kTrue ? kTrue : kMaybe);
    }
    case Op::Or: {
      Truth ta = truth(a), tb = truth(b);
      if (ta == kTrue || tb == kTrue) return point(1);
      return boolI(ta == kFalse && tb == kFalse ? kFalse : kMaybe);
    }
    case Op::Not: {
      Truth t = truth(a);
      return boolI(t == kMaybe ? kMaybe : (t == kTrue ? kFalse : kTrue));
    }
    case Op::Select: {
      Truth t = truth(a);
      if (t == kTrue) return b;
      if (t == kFalse) return c;
      return hull(b, c);
    }
    case Op::ZeroSetHint: return a;
    case Op::Const:
    case Op::Input:
    case Op::Param:
    case Op::LoadVar:
    case Op::StoreVar:
    case Op::LoadIdx:
    case Op::StoreIdx:
    case Op::If:
    case Op::Else:
    case Op::EndIf:
    case Op::Loop:
    case Op::LoopTest:
    case Op::EndLoop: break;
  }
  unexpectedOp(op, "iv::pureOp");  // not an arithmetic op
}
}  // namespace

}  // namespace hfc::iv
