// Reference mode: the approximate method of docs/ray_methods.md in double precision on the
// strict point evaluator (domain errors read as "outside"), with step/8 and tolerance 1e-7,
// Newton and normals from the exact gradient evaluator. One ray at a time: slow, and the
// accuracy yardstick for the fast paths.
#pragma once

#include <vector>

#include "cpu/ray_batch.h"
#include "hfc/eval/evaluators.h"

namespace frep::cpu {

constexpr int kReferenceStepDivisor = 8;
constexpr double kReferenceTolerance = 1e-7;
// A Newton step shorter than this fraction of the tolerance ends the refinement.
constexpr double kReferenceConverged = 1e-3;

class ReferenceKernel : public SurfaceKernel {
 public:
  ReferenceKernel(const hfc::Program& program);
  void prepare(const MethodParams& method, const std::vector<double>& params) override;
  void intersect(RayBatch& rays) override;
  void colors(const float* xs, const float* ys, const float* zs, float* r, float* g, float* b,
              int n) override;

 private:
  double f(const DVec3& o, const DVec3& d, double t) const;
  void gradAt(const DVec3& o, const DVec3& d, double t, double& value, DVec3& grad) const;
  void intersectOne(RayBatch& rays, int i);

  MethodParams method_;
  int aDim_;
  hfc::PointEvaluator point_;  // f: the value program (hfc/eval/value_program.h)
  hfc::GradientEvaluator grad_;
  hfc::PointEvaluator attrs_;  // colours: the full program, NaN where it has no value
  std::vector<double> params_;
  mutable bool capped_ = false;  // f met a loop cap since the search began
};

}  // namespace frep::cpu
