// Forward-mode gradient evaluator: the strict interpreter over dual numbers; control flow
// follows the point value, errors are the point evaluator's.
#include <cmath>

#include "hfc/eval/control_map.h"
#include "hfc/eval/dual.h"
#include "hfc/eval/evaluators.h"
#include "hfc/eval/scratch.h"
#include "hfc/eval/strict_interpreter.h"

namespace hfc {

namespace {
struct DualTraits {
  using V = Dual;
  static Dual constant(double c) { return Dual{c, {0, 0, 0}}; }
  static Dual input(double x, int ia) {
    Dual r{x, {0, 0, 0}};
    if (ia >= 0 && ia < 3) r.d[ia] = 1.0;
    return r;
  }
  static double value(const Dual& v) { return v.v; }
  static Dual op(Op op, const Dual& a, const Dual& b, const Dual& c, DomainErr& err) {
    return dualOp(op, a, b, c, err);
  }
};
}  // namespace

struct GradientEvaluator::Impl {
  const Program prog;
  ControlMap ctl;
  explicit Impl(const Program& p) : prog(p), ctl(p) {}
};

GradientEvaluator::GradientEvaluator(const Program& p) : impl_(std::make_unique<Impl>(p)) {}
GradientEvaluator::~GradientEvaluator() = default;

GradientResult GradientEvaluator::eval(std::span<const double> x,
                                       std::span<const double> params) const {
  const Program& p = impl_->prog;
  const size_t n = p.code.size();
  const size_t ns = p.slots.size();
  Dual* val = threadScratch<Dual, 0>(n + ns);
  Dual* slot = val + n;
  unsigned char* init = threadScratch<unsigned char, 1>(ns);
  int* counters = threadScratch<int, 1>(n);
  GradientResult r;
  r.status = strict::run<DualTraits>(p, impl_->ctl, x, params, val, slot, init, counters, nullptr);
  if (r.status != EvalStatus::Ok || p.result < 0) {
    r.value = std::nan("");
    return r;
  }
  const Dual& v = val[p.result];
  r.value = v.v;
  for (int i = 0; i < 3; ++i) r.grad[i] = v.d[i];
  return r;
}

}  // namespace hfc
