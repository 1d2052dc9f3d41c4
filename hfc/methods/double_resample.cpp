// DoubleResampler: the point and gradient evaluators (double) on the model's value program.
#include "hfc/methods/double_resample.h"

#include <algorithm>

#include "hfc/eval/value_program.h"
#include "hfc/batch/batch_evaluator.h"

namespace hfc {

DoubleResampler::DoubleResampler(const Program& p)
    : point_(valueProgram(p)), params_(std::max(p.aDim, 1), 0.0) {}

void DoubleResampler::setParams(std::span<const double> params) {
  for (size_t i = 0; i < params_.size(); ++i) params_[i] = i < params.size() ? params[i] : 0.0;
}

float DoubleResampler::valueAt(float x, float y, float z) const {
  const double p[3] = {x, y, z};
  double v = NAN;
  if (point_.evalInto(p, params_, v, {}) != EvalStatus::Ok) return NAN;
  return v > 0 ? FLT_MAX : (v <= 0 ? -FLT_MAX : NAN);
}

void DoubleResampler::resample(const float* x, const float* y, const float* z, float* f,
                               int n) const {
  for (int j = 0; j < n; ++j)
    if (!std::isfinite(f[j]) && !isLoopCapNaN(f[j])) f[j] = valueAt(x[j], y[j], z[j]);
}

bool DoubleResampler::normalAt(float x, float y, float z, float h, float n[3]) const {
  double g[3];
  for (int k = 0; k < 3; ++k) {
    double p[3] = {x, y, z}, hi = NAN, lo = NAN;
    p[k] = static_cast<double>(k == 0 ? x : k == 1 ? y : z) + static_cast<double>(h);
    if (point_.evalInto(p, params_, hi, {}) != EvalStatus::Ok) return false;
    p[k] = static_cast<double>(k == 0 ? x : k == 1 ? y : z) - static_cast<double>(h);
    if (point_.evalInto(p, params_, lo, {}) != EvalStatus::Ok) return false;
    g[k] = hi - lo;
  }
  const double l = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  if (!(l > 0) || !std::isfinite(l)) return false;
  for (int k = 0; k < 3; ++k) n[k] = static_cast<float>(-g[k] / l);
  return true;
}

}  // namespace hfc
