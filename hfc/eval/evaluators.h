// The four CPU evaluators over one IR Program. Each is built once per Program (it prepares
// a tape) and then called many times; none of them allocates per call.
//   point:    double, strict (domain errors reported, never a stale value)
//   (batch, float SIMD over many points: hfc/batch/batch_evaluator.h)
//   interval: sound enclosures over boxes
//   gradient: exact forward-mode derivatives d/dx[1..3]
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hfc/ir/ir.h"

namespace hfc {

enum class EvalStatus { Ok, DomainError, LoopCap };

struct PointResult {
  double value = 0.0;
  std::vector<double> attrs;  // s[1..K] after the evaluation (start: all zero)
  EvalStatus status = EvalStatus::Ok;
  std::string error;  // e.g. "3:12: division by zero"
};

class PointEvaluator {
 public:
  explicit PointEvaluator(const Program& p);
  ~PointEvaluator();
  // x has xDim entries (extra are ignored, missing are 0); params has aDim entries.
  PointResult eval(std::span<const double> x, std::span<const double> params) const;
  // Allocation-free form: writes the value (NaN on error) and up to attrs.size() attributes;
  // no message text.
  EvalStatus evalInto(std::span<const double> x, std::span<const double> params, double& value,
                      std::span<double> attrs) const;

 private:
  EvalStatus run(std::span<const double> x, std::span<const double> params, double& value,
                 std::span<double> attrs, std::string* error) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A closed interval [lo, hi]. lo > hi (canonically [+inf, -inf]) is the empty interval: the
// point evaluator reports an error at every point of the box (no value exists there).
struct Interval {
  double lo = 0.0, hi = 0.0;
  bool empty() const { return !(lo <= hi); }
  bool contains(double v) const { return lo <= v && v <= hi; }
};

class IntervalEvaluator {
 public:
  explicit IntervalEvaluator(const Program& p);
  ~IntervalEvaluator();
  // Encloses f over the box x[i] in [lo, hi] (coordinates beyond x.size() are 0); params
  // are exact. Sound for the strict point semantics: every value the point evaluator returns
  // with status Ok at a point of the box lies in the result; the result is empty when no
  // point of the box has a value, and [-inf, inf] when a loop may reach its cap.
  // Thread-safe (per-thread scratch), no allocation per call.
  Interval eval(std::span<const Interval> x, std::span<const double> params) const;
  // The ray segment origin + t*dir, t in [t.lo, t.hi], enclosed in a box (outward rounded)
  // and evaluated: the building block of the interval ray method (x[1..3] only).
  Interval evalSegment(const double origin[3], const double dir[3], Interval t,
                       std::span<const double> params) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct GradientResult {
  double value = 0.0;
  double grad[3] = {0, 0, 0};
  EvalStatus status = EvalStatus::Ok;
};

class GradientEvaluator {
 public:
  explicit GradientEvaluator(const Program& p);
  ~GradientEvaluator();
  GradientResult eval(std::span<const double> x, std::span<const double> params) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hfc
