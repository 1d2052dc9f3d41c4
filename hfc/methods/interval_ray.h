// The interval method along one ray (paper section 4.1.3): bisection of the t-range with an
// explicit stack, nearest half first, keeping the nearest sub-range whose enclosure may contain
// the surface, until it is narrower than the tolerance; the root is then refined on point
// values. No recursion, so the same algorithm runs in GLSL (gpu/shaders/root_interval.glsl).
//
// A full stack is never a silent miss: the sub-range that could not be split further is
// searched with a uniform sign search instead, and the event is counted.
//
// Loop caps (docs/ray_methods.md): a point value whose evaluation stops at a loop cap ends the
// ray as a miss, as the approximate method's first capped sample does. Ranges are examined
// nearest first, so that is the first capped point the search meets, and a runaway loop costs
// one descent to the tolerance per ray instead of a walk over the whole capped stretch.
//
// Work per ray is bounded (docs/ray_methods.md, "Float overflow"): a ray that would examine
// more than maxPops ranges ends as a miss and is counted with the full-stack events, as the
// approximate method's sign search ends at maxSteps. Enclosures that never exclude 0 would
// otherwise split every ray down to the tolerance.
//
// Overflow (docs/ray_methods.md, "Float overflow"): an enclosure whose arithmetic overflowed
// (the enclosure function returns true: the GPU's float form past float's range, the CPU's
// past double's) still drops or takes its range where its bounds decide it, but is never
// split: the range is searched with the sign search on point values, as a full stack's, so an
// overflowing model costs what the approximate method costs and gets the point values' answer.
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace hfc {

// The cap on ranges examined per ray, from the sign search's cap on steps: 4 x maxSteps
// (16384 by default) leaves the shipped models' images as they were (shikki's longest grazing
// rays take more than 4096; the few past 16384 miss anyway), so it ends only searches that
// would split a whole ray to the tolerance.
inline int intervalMaxPops(int maxSteps) {
  return static_cast<int>(std::min<long>(4L * std::max(maxSteps, 1), 1L << 30));
}

struct IntervalRayOptions {
  double tolerance = 1e-4;     // width of the final t-range
  int stackDepth = 32;         // entries (the GPU uses a fixed array of this size)
  double fallbackStep = 0.05;  // sign-search step inside an unsplittable range
  bool seekExit = false;       // look for the first t where the ray leaves the solid
  int maxPops = 0;             // ranges examined per ray before it is a miss (0: no cap)
};

struct IntervalRayHit {
  bool hit = false;
  double t = 0;
  int pops = 0;                   // ranges examined (the step-count layer)
  bool stackFull = false;         // the fallback search ran
  bool loopCapped = false;        // ended (a miss) at a point value that stopped at a loop cap
  bool popCapped = false;         // ended (a miss) after examining maxPops ranges
  bool overflowSearched = false;  // an overflowed range was searched on point values
};

// encl(ta, tb, lo, hi): an enclosure [lo, hi] of f over the ray segment [ta, tb]; it may
// return a bool, true where the enclosure's arithmetic overflowed.
// value(t): f at the ray point t (for the final refinement).
// capped(): whether the last value(t) stopped at a loop cap.
template <class Enclose, class Value, class Capped>
IntervalRayHit intervalIntersect(Enclose encl, Value value, Capped capped, double t0, double t1,
                                 const IntervalRayOptions& opt) {
  IntervalRayHit h;
  // Inside is f > 0 (docs/ray_methods.md): an entry looks for f > 0, an exit for f <= 0 or
  // no value (NaN). A capped point is on neither side: it ends the search (h.loopCapped).
  auto inside = [&](double t) {
    const double f = value(t);
    if (capped()) {
      h.loopCapped = true;
      return false;
    }
    return opt.seekExit ? !(f > 0) : f > 0;
  };
  auto endedAtCap = [&] {
    if (!h.loopCapped) return false;
    h.hit = false;
    return true;
  };
  constexpr int kMaxStack = 64;
  double sa[kMaxStack], sb[kMaxStack];
  const int cap = std::clamp(opt.stackDepth, 2, kMaxStack);
  int sp = 0;
  sa[sp] = t0;
  sb[sp] = t1;
  ++sp;
  while (sp > 0) {
    if (opt.maxPops > 0 && h.pops >= opt.maxPops) {
      h.popCapped = true;
      return h;
    }
    --sp;
    double a = sa[sp], b = sb[sp];
    ++h.pops;
    double lo, hi;
    bool overflowed = false;
    if constexpr (std::is_same_v<decltype(encl(a, b, lo, hi)), bool>)
      overflowed = encl(a, b, lo, hi);
    else
      encl(a, b, lo, hi);
    // none: no point of the range is on the sought side; all: every point is. An empty
    // enclosure (lo > hi: no point has a value) is all outside.
    const bool empty = !(lo <= hi) && !std::isnan(lo) && !std::isnan(hi);
    const bool none = opt.seekExit ? !empty && lo > 0 : empty || hi <= 0;
    const bool all = opt.seekExit ? empty || hi <= 0 : !empty && lo > 0;
    if (none) continue;  // (a NaN enclosure is kept and split)
    if (all) {           // entirely on the sought side: the nearest such point is a
      h.hit = true;
      h.t = a;
      return h;
    }
    if (b - a <= opt.tolerance) {
      // the enclosure straddles 0 on a tiny range: confirm with point values and refine
      bool ia = inside(a);
      if (endedAtCap()) return h;
      if (ia) {
        h.hit = true;
        h.t = a;
        return h;
      }
      bool ib = inside(b);
      if (endedAtCap()) return h;
      if (!ib) continue;  // over-estimation (or a feature thinner than the tolerance)
      for (int k = 0; k < 8; ++k) {
        double m = 0.5 * (a + b);
        const bool im = inside(m);
        if (endedAtCap()) return h;
        (im ? b : a) = m;
      }
      h.hit = true;
      h.t = 0.5 * (a + b);
      return h;
    }
    if (sp + 2 > cap || overflowed) {
      // cannot split (or not worth it): uniform sign search over [a, b], then bisection on
      // point values
      (overflowed ? h.overflowSearched : h.stackFull) = true;
      double prev = a;
      const bool ia = inside(a);
      if (endedAtCap()) return h;
      if (ia) {
        h.hit = true;
        h.t = a;
        return h;
      }
      for (double t = std::min(a + opt.fallbackStep, b);; t = std::min(t + opt.fallbackStep, b)) {
        const bool it = inside(t);
        if (endedAtCap()) return h;
        if (it) {
          double lo2 = prev, hi2 = t;
          while (hi2 - lo2 > opt.tolerance) {
            double m = 0.5 * (lo2 + hi2);
            const bool im = inside(m);
            if (endedAtCap()) return h;
            (im ? hi2 : lo2) = m;
          }
          h.hit = true;
          h.t = 0.5 * (lo2 + hi2);
          return h;
        }
        prev = t;
        if (t >= b) break;
      }
      continue;
    }
    double m = 0.5 * (a + b);
    sa[sp] = m;  // far half below, near half on top
    sb[sp] = b;
    ++sp;
    sa[sp] = a;
    sb[sp] = m;
    ++sp;
  }
  return h;
}

// For functions without loops: no point value stops at a cap.
template <class Enclose, class Value>
IntervalRayHit intervalIntersect(Enclose encl, Value value, double t0, double t1,
                                 const IntervalRayOptions& opt) {
  return intervalIntersect(
      encl, value, [] { return false; }, t0, t1, opt);
}

}  // namespace hfc
