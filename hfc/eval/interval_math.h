// Interval arithmetic for the interval evaluator: sound enclosures of every pure op under the
// strict HyperFun semantics (the set of values the point evaluator can return for operands in
// the given intervals; points where it reports an error contribute nothing, so an op defined
// nowhere in its operand box gives the empty interval). Outward rounding: endpoints computed
// in round-to-nearest are moved outward by one ulp (basic ops) or two (libm functions).
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "hfc/eval/evaluators.h"
#include "hfc/eval/hf_math.h"

namespace hfc::iv {

using I = Interval;
constexpr double kInf = std::numeric_limits<double>::infinity();

inline I empty() { return {kInf, -kInf}; }
inline I entire() { return {-kInf, kInf}; }
inline I point(double v) { return {v, v}; }
inline bool isEmpty(const I& a) { return !(a.lo <= a.hi); }
inline I hull(const I& a, const I& b) {
  if (isEmpty(a)) return b;
  if (isEmpty(b)) return a;
  return {std::fmin(a.lo, b.lo), std::fmax(a.hi, b.hi)};
}
inline bool sameInterval(const I& a, const I& b) {
  return (isEmpty(a) && isEmpty(b)) || (a.lo == b.lo && a.hi == b.hi);
}

// The next double toward +inf / -inf (as nextafter, inline): +inf and NaN stay.
inline double up(double x) {
  if (!(x < kInf)) return x;
  if (x == 0) return std::numeric_limits<double>::denorm_min();
  uint64_t b = std::bit_cast<uint64_t>(x);
  b += x > 0 ? 1 : static_cast<uint64_t>(-1);
  return std::bit_cast<double>(b);
}
inline double down(double x) { return -up(-x); }
inline double down2(double x) { return down(down(x)); }
inline double up2(double x) { return up(up(x)); }
// NaN endpoints (inf - inf, 0 * inf) become the widest bound.
inline I fix(double lo, double hi) {
  if (std::isnan(lo)) lo = -kInf;
  if (std::isnan(hi)) hi = kInf;
  return {lo, hi};
}
inline I widen1(double lo, double hi) { return fix(down(lo), up(hi)); }
inline I widen2(double lo, double hi) { return fix(down2(lo), up2(hi)); }
// Widens by an absolute error bound err on each side (for formulas with cancellation).
inline I widenAbs(double lo, double hi, double err) { return fix(down(lo - err), up(hi + err)); }
inline I intersect(const I& a, double lo, double hi) {
  I r{std::fmax(a.lo, lo), std::fmin(a.hi, hi)};
  return isEmpty(r) ? empty() : r;
}

// Three-valued truth (|v| >= EPS): 1 true everywhere, 0 false everywhere, -1 undecided.
enum Truth { kFalse = 0, kTrue = 1, kMaybe = -1 };
inline Truth truth(const I& a) {
  if (isEmpty(a)) return kMaybe;
  if (a.lo >= kEps || a.hi <= -kEps) return kTrue;
  if (a.lo > -kEps && a.hi < kEps) return kFalse;
  return kMaybe;
}
inline I boolI(Truth t) { return t == kTrue ? point(1) : (t == kFalse ? point(0) : I{0, 1}); }

I add(const I& a, const I& b);
I sub(const I& a, const I& b);
I mul(const I& a, const I& b);
I div(const I& a, const I& b);
I pow(const I& a, const I& b);
I powInt(const I& a, int n);  // a^n (n >= 0) on an interval, by sign pieces; even n >= 0
I sqrt(const I& a);
I sin(const I& a);
I cos(const I& a);
I tan(const I& a);
I atan2(const I& y, const I& x);
I fmod(const I& a, const I& b);
I frac(const I& a);

// Every pure op (leaves excluded).
I pureOp(Op op, const I& a, const I& b, const I& c);

// Overflow (docs/ray_methods.md, "Float overflow"): set, per thread, when an op's enclosure got
// an infinite or NaN bound from finite operands (its arithmetic left double's range; tan at a
// pole and log at 0 are unbounded, not overflow). takeOverflow returns the flag and clears it.
bool takeOverflow();

}  // namespace hfc::iv
