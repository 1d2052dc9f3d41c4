// The strict double point evaluator: the shared strict interpreter over doubles.
#include <cmath>

#include "hfc/eval/control_map.h"
#include "hfc/eval/evaluators.h"
#include "hfc/eval/hf_math.h"
#include "hfc/eval/scratch.h"
#include "hfc/eval/strict_interpreter.h"

namespace hfc {

namespace {
struct DoubleTraits {
  using V = double;
  static double constant(double c) { return c; }
  static double input(double x, int) { return x; }
  static double value(double v) { return v; }
  static double op(Op op, double a, double b, double c, DomainErr& err) {
    return hfPureOp(op, a, b, c, err);
  }
};
}  // namespace

struct PointEvaluator::Impl {
  const Program prog;
  ControlMap ctl;
  explicit Impl(const Program& p) : prog(p), ctl(p) {}
};

PointEvaluator::PointEvaluator(const Program& p) : impl_(std::make_unique<Impl>(p)) {}
PointEvaluator::~PointEvaluator() = default;

PointResult PointEvaluator::eval(std::span<const double> x, std::span<const double> params) const {
  PointResult res;
  res.attrs.resize(impl_->prog.attrSlots.size());
  res.status = run(x, params, res.value, res.attrs, &res.error);
  return res;
}

EvalStatus PointEvaluator::evalInto(std::span<const double> x, std::span<const double> params,
                                    double& value, std::span<double> attrs) const {
  return run(x, params, value, attrs, nullptr);
}

EvalStatus PointEvaluator::run(std::span<const double> x, std::span<const double> params,
                               double& value, std::span<double> attrs, std::string* error) const {
  const Program& p = impl_->prog;
  const size_t n = p.code.size();
  const size_t ns = p.slots.size();
  double* val = threadScratch<double, 0>(n + ns);
  double* slot = val + n;
  unsigned char* init = threadScratch<unsigned char, 0>(ns);
  int* counters = threadScratch<int, 0>(n);
  EvalStatus st =
      strict::run<DoubleTraits>(p, impl_->ctl, x, params, val, slot, init, counters, error);
  if (st != EvalStatus::Ok) {
    value = std::nan("");
    return st;
  }
  value = p.result >= 0 ? val[p.result] : 0.0;
  for (size_t i = 0; i < p.attrSlots.size() && i < attrs.size(); ++i)
    attrs[i] = slot[p.attrSlots[i]];
  return st;
}

}  // namespace hfc
