// Span culling (span_cull.h): the proof over a ray segment, and the runs it takes out of a
// search's sample ranges.
#include "hfc/methods/span_cull.h"

#include <algorithm>
#include <cmath>

#include "hfc/methods/sign_grid.h"

namespace hfc {

bool spanCullPays(const Program& program, const float lo[3], const float hi[3], float step,
                  int maxSteps) {
  if (std::any_of(program.code.begin(), program.code.end(),
                  [](const Instr& in) { return in.op == Op::Loop; }))
    return false;
  double d2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double e = static_cast<double>(hi[a]) - lo[a];
    d2 += e * e;
  }
  const double samples = std::sqrt(d2) / step;
  return step > 0 && samples >= kSpanCullMinSamples && maxSteps >= kSpanCullMinSamples;
}

bool segmentProven(const IntervalEvaluator& f, std::span<const double> params, const float o[3],
                   const float d[3], float ta, float tb, bool seekExit) {
  Interval box[3];
  for (int a = 0; a < 3; ++a) {
    // the samples are o + t d in float: a few units in the last place from the exact points
    const double pa = static_cast<double>(o[a]) + static_cast<double>(ta) * d[a];
    const double pb = static_cast<double>(o[a]) + static_cast<double>(tb) * d[a];
    const double pad =
        kSpanCullPad * (std::fabs(o[a]) + std::max(std::fabs(ta), std::fabs(tb)) * std::fabs(d[a]));
    box[a] = {std::min(pa, pb) - pad, std::max(pa, pb) + pad};
    if (!std::isfinite(box[a].lo) || !std::isfinite(box[a].hi)) return false;
  }
  const CellSign s = classifyEnclosure(f.eval(std::span<const Interval>(box, 3), params));
  return s == (seekExit ? CellSign::Inside : CellSign::Outside);
}

int cullRanges(const IntervalEvaluator& f, std::span<const double> params, const float o[3],
               const float d[3], float t0, float t1, float step, bool seekExit, int* ranges,
               int nRanges, int maxRanges) {
  if (maxRanges <= 0) return 0;
  auto tAt = [&](int k) { return std::min(t0 + static_cast<float>(k) * step, t1); };
  int out[2 * 64];
  const int cap = std::min(maxRanges, 64);
  int n = 0;
  auto push = [&](int a, int b) {
    if (n < cap) {
      out[2 * n] = a, out[2 * n + 1] = b, ++n;
    } else {
      out[2 * n - 1] = b;  // full: the last range widened over the rest
    }
  };
  for (int r = 0; r < nRanges; ++r) {
    const int first = ranges[2 * r], end = ranges[2 * r + 1];
    int keepStart = first;       // the run of samples kept so far: [keepStart, k - 1]
    bool neighbourOnly = false;  // that run is only a proven run's last sample
    int len = kSpanCullFirstRun;
    for (int k = first; k <= end;) {
      bool proven = false;
      int ke = k;
      for (int run = len; run >= kSpanCullFirstRun && !proven; run /= 2) {
        ke = std::min(k + run - 1, end);
        if (ke <= k) break;
        proven = segmentProven(f, params, o, d, tAt(k), tAt(ke), seekExit);
        if (proven) len = std::min(2 * run, kSpanCullLongestRun);
      }
      if (proven) {
        if (!neighbourOnly && keepStart <= k - 1) push(keepStart, k - 1);
        keepStart = ke, neighbourOnly = true;
        k = ke + 1;
      } else {
        len = kSpanCullFirstRun;
        neighbourOnly = false;
        k = std::min(k + kSpanCullFirstRun, end + 1);
      }
    }
    if (!neighbourOnly) push(keepStart, end);
  }
  std::copy(out, out + 2 * n, ranges);
  return n;
}

}  // namespace hfc
