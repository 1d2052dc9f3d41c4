// The strict double point evaluator: interprets Program::code with structured control flow,
// per-slot "initialised" flags and the reference's run-time errors ("line:col: message").
#include <cmath>
#include <cstdio>

#include "hfc/eval/control_map.h"
#include "hfc/eval/evaluators.h"
#include "hfc/eval/hf_math.h"
#include "hfc/eval/scratch.h"

namespace hfc {

struct PointEvaluator::Impl {
  const Program prog;
  ControlMap ctl;
  explicit Impl(const Program& p) : prog(p), ctl(p) {}
};

PointEvaluator::PointEvaluator(const Program& p) : impl_(std::make_unique<Impl>(p)) {}
PointEvaluator::~PointEvaluator() = default;

namespace {

std::string locMessage(const Instr& in, const std::string& msg) {
  if (in.loc.line <= 0) return msg;
  return std::to_string(in.loc.line) + ":" + std::to_string(in.loc.col) + ": " + msg;
}

// Rounds an index value and range-checks it; returns the 0-based element or -1.
int elementIndex(double v, int size) {
  double r = hfRound(v);
  if (!(r >= 1.0 && r <= static_cast<double>(size))) return -1;
  return static_cast<int>(r) - 1;
}

}  // namespace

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
  const std::vector<int>& match = impl_->ctl.match;
  const size_t n = p.code.size();
  const int ns = p.slotCount();
  double* val = threadScratch<double, 0>(n + ns);
  double* slot = val + n;
  unsigned char* init = threadScratch<unsigned char, 0>(ns);
  for (int s = 0; s < ns; ++s) {
    bool isS = p.slots[s].role == SlotRole::S;
    slot[s] = 0.0;
    init[s] = isS ? 1 : 0;
  }

  EvalStatus status = EvalStatus::Ok;
  auto fail = [&](const Instr& in, EvalStatus st, const std::string& msg) {
    status = st;
    if (error) *error = locMessage(in, msg);
    value = std::nan("");
  };

  size_t pc = 0;
  while (pc < n) {
    const Instr& in = p.code[pc];
    switch (in.op) {
      case Op::Const: val[pc] = in.imm; break;
      case Op::Input:
        val[pc] = in.ia >= 0 && static_cast<size_t>(in.ia) < x.size() ? x[in.ia] : 0.0;
        break;
      case Op::Param:
        val[pc] = in.ia >= 0 && static_cast<size_t>(in.ia) < params.size() ? params[in.ia] : 0.0;
        break;
      case Op::LoadVar:
        if (!init[in.ia]) {
          fail(in, EvalStatus::DomainError,
               std::string(domainErrText(DomainErr::Uninit)) + " " + p.slots[in.ia].name);
          return status;
        }
        val[pc] = slot[in.ia];
        break;
      case Op::StoreVar:
        slot[in.ia] = val[in.a];
        init[in.ia] = 1;
        break;
      case Op::LoadIdx: {
        int e = elementIndex(val[in.a], in.ib);
        if (e < 0) {
          fail(in, EvalStatus::DomainError, domainErrText(DomainErr::IndexRange));
          return status;
        }
        if (!init[in.ia + e]) {
          fail(in, EvalStatus::DomainError,
               std::string(domainErrText(DomainErr::Uninit)) + " " + p.slots[in.ia + e].name);
          return status;
        }
        val[pc] = slot[in.ia + e];
        break;
      }
      case Op::StoreIdx: {
        int e = elementIndex(val[in.a], in.ib);
        if (e < 0) {
          fail(in, EvalStatus::DomainError, domainErrText(DomainErr::IndexRange));
          return status;
        }
        slot[in.ia + e] = val[in.b];
        init[in.ia + e] = 1;
        break;
      }
      case Op::If:
        if (!hfTruth(val[in.a])) pc = match[pc];  // to Else or EndIf; continue after it
        break;
      case Op::Else: pc = match[pc]; break;  // end of the then-part: skip to EndIf
      case Op::EndIf: break;
      case Op::Loop: val[pc] = 0.0; break;  // iteration counter
      case Op::LoopTest:
        if (!hfTruth(val[in.a])) {
          pc = match[pc];  // EndLoop; continue after it
        } else {
          int loop = match[match[pc]];
          int cap = loopCapOf(p, loop);
          if (++val[loop] > cap) {
            fail(in, EvalStatus::LoopCap,
                 "loop iteration cap " + std::to_string(cap) + " reached");
            return status;
          }
        }
        break;
      case Op::EndLoop: pc = match[pc]; break;  // back to Loop; continue after it
      default: {
        DomainErr err = DomainErr::None;
        const int ar = opInfo(in.op).arity;
        double a = ar > 0 ? val[in.a] : 0.0;
        double b = ar > 1 ? val[in.b] : 0.0;
        double c = ar > 2 ? val[in.c] : 0.0;
        val[pc] = hfPureOp(in.op, a, b, c, err);
        if (err != DomainErr::None) {
          fail(in, EvalStatus::DomainError, domainErrText(err));
          return status;
        }
        break;
      }
    }
    ++pc;
  }
  value = p.result >= 0 ? val[p.result] : 0.0;
  for (size_t i = 0; i < p.attrSlots.size() && i < attrs.size(); ++i) attrs[i] = slot[p.attrSlots[i]];
  return status;
}

}  // namespace hfc
