// libFuzzer, differential: the float SIMD batch evaluator against the double point evaluator
// at the same (float) points. Where the model is well conditioned at a point (the point
// evaluator's value is finite, moderate, and barely moves when the point moves by a few float
// ulps), the batch value must have a value and lie within float error of the double one.
// Points near a domain edge or a discontinuity, and points with no value, are left out: float
// and double may legitimately fall on different sides there. So are points where an
// intermediate value may leave float's range (hfc::mayLeaveFloatRange over the point's box):
// there float is IEEE float, inf or NaN, and the searches evaluate the sample again in double
// (docs/ray_methods.md, "Float overflow"; tests/batch/float_overflow_test.cpp).
#include <algorithm>
#include <array>

#include "hfc/batch/batch_evaluator.h"
#include "hfc/eval/evaluators.h"
#include "hfc/methods/float_range.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

// The point evaluator's values at p moved by a relative 1e-6 along each axis, both ways:
// their spread, or nothing when any of them has no value.
std::optional<double> spreadAround(const hfc::PointEvaluator& pe, const std::vector<double>& p,
                                   const std::vector<double>& a, double centre) {
  double lo = centre, hi = centre;
  for (int k = 0; k < 3; ++k)
    for (double s : {-1.0, 1.0}) {
      std::vector<double> q(p);
      q[k] += s * 1e-6 * std::max(1.0, std::fabs(q[k]));
      hfc::PointResult r = pe.eval(q, a);
      if (r.status != hfc::EvalStatus::Ok || !std::isfinite(r.value)) return std::nullopt;
      lo = std::min(lo, r.value);
      hi = std::max(hi, r.value);
    }
  return hi - lo;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto p = frep::fuzz::compileInput(data, size, true);
  if (!p || p->xDim > 3) return 0;  // the batch evaluator takes x[1..3]
  const auto& pts = frep::fuzz::samplePoints();
  std::vector<float> xs, ys, zs;
  for (const auto& c : pts) {
    xs.push_back(static_cast<float>(c[0]));
    ys.push_back(static_cast<float>(c[1]));
    zs.push_back(static_cast<float>(c[2]));
  }
  std::vector<double> a = frep::fuzz::params(*p);
  std::vector<float> af(a.begin(), a.end());
  hfc::BatchEvaluator be(*p);
  be.setParams(af);
  const int n = static_cast<int>(xs.size());
  std::vector<float> out(n);
  be.eval(xs.data(), ys.data(), zs.data(), out.data(), n);
  hfc::PointEvaluator pe(*p);
  for (int i = 0; i < n; ++i) {
    std::vector<double> x = {xs[i], ys[i], zs[i]};
    hfc::PointResult r = pe.eval(x, a);
    if (r.status != hfc::EvalStatus::Ok || !std::isfinite(r.value) || std::fabs(r.value) > 1e6)
      continue;
    if (hfc::mayLeaveFloatRangeNear(*p, x, a)) continue;
    std::optional<double> spread = spreadAround(pe, x, a, r.value);
    if (!spread || *spread > 1e-3 * std::max(1.0, std::fabs(r.value))) continue;
    double tolerance = 1e-3 * std::max(1.0, std::fabs(r.value)) + 100 * *spread;
    if (!std::isfinite(out[i]) || std::fabs(out[i] - r.value) > tolerance) __builtin_trap();
  }
  return 0;
}
