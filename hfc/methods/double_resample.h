// The double re-evaluation of float samples with no finite value (docs/ray_methods.md, "Float
// overflow"), for the CPU's float searches: a sample whose float value is NaN or +-inf is
// evaluated again in double on the model's full value program (never a pruned tape) and
// replaced by the sign of that value, carried as +-FLT_MAX (NaN where the double evaluation
// has no value either: a domain error stays outside). A bracket with such an end is refined by
// bisection on the samples' signs (the hit its found end), and a hit whose float gradient is
// not finite takes its normal from the double gradient. The GPU's twin is hfValueAt
// (gpu/shaders/root_approx.glsl).
#pragma once

#include <cfloat>
#include <cmath>
#include <span>
#include <vector>

#include "hfc/eval/evaluators.h"
#include "hfc/ir/ir.h"

namespace hfc {

class DoubleResampler {
 public:
  explicit DoubleResampler(const Program& p);
  void setParams(std::span<const double> params);
  // Replaces every f[j] that is not finite, except a loop cap's NaN (the ray ends there).
  void resample(const float* x, const float* y, const float* z, float* f, int n) const;
  // The sign of f at one point, as resample() spells it.
  float valueAt(float x, float y, float z) const;
  // The outward unit normal -grad f / |grad f| at a point from the double gradient (the GPU's
  // hf_gradient_d); false where it has none (no value, zero or not finite).
  bool normalAt(float x, float y, float z, float n[3]) const;
  // Whether a bracket end's value came from double: the refinement bisects there.
  static bool fromDouble(float f) { return !(std::fabs(f) < FLT_MAX); }

 private:
  // The value program as one straight line of pure ops when it has no branch, loop or
  // computed index (most models): the same double values as the strict point evaluator, in
  // a fraction of its time (it is what a search on an overflowing model mostly runs).
  struct Step {
    Op op;
    int a, b, c;  // operand steps; Input: the axis; Param: the index
    double imm;   // Const
  };
  bool buildStraight(const Program& p);
  double value(const double x[3]) const;  // NaN where the model has no value
  // value() at m points at once (structure of arrays), one pass over the line per step
  void values(const double* x, const double* y, const double* z, int m, double* out) const;

  PointEvaluator point_;
  GradientEvaluator grad_;
  std::vector<double> params_;
  std::vector<Step> steps_;  // empty: the point evaluator
  int result_ = -1;
};

}  // namespace hfc
