// The strict tape interpreter shared by the point (double) and gradient (Dual) evaluators:
// structured control flow following the point value, per-slot "initialised" flags, index
// rounding and range checks, the loop cap, and the reference's run-time errors.
// Traits T provide: V (value type), constant(double), input(double, int ia), value(const V&),
// op(Op, a, b, c, DomainErr&).
#pragma once

#include <cmath>
#include <cstring>
#include <span>
#include <string>

#include "hfc/eval/control_map.h"
#include "hfc/eval/evaluators.h"
#include "hfc/eval/hf_math.h"

namespace hfc::strict {

inline std::string locMessage(const Instr& in, const std::string& msg) {
  if (in.loc.line <= 0) return msg;
  return std::to_string(in.loc.line) + ":" + std::to_string(in.loc.col) + ": " + msg;
}

// Rounds an index value and range-checks it; returns the 0-based element or -1.
inline int elementIndex(double v, int size) {
  double r = hfRound(v);
  if (!(r >= 1.0 && r <= static_cast<double>(size))) return -1;
  return static_cast<int>(r) - 1;
}

// Runs the program. val has code.size() entries, slot and init slotCount() entries; counters
// has code.size() entries (loop iteration counts). On error fills *error when non-null and
// returns the status; the result is val[p.result] and the slots on Ok.
template <class T>
EvalStatus run(const Program& p, const ControlMap& ctl, std::span<const double> x,
               std::span<const double> params, typename T::V* val, typename T::V* slot,
               unsigned char* init, int* counters, std::string* error) {
  using V = typename T::V;
  const std::vector<int>& match = ctl.match;
  const size_t n = p.code.size();
  const int ns = p.slotCount();
  for (int s = 0; s < ns; ++s) slot[s] = T::constant(0.0);
  if (ns > 0) std::memcpy(init, ctl.initialInit.data(), ns);
  auto fail = [&](const Instr& in, EvalStatus st, const std::string& msg) {
    if (error) *error = locMessage(in, msg);
    return st;
  };
  auto uninit = [&](const Instr& in, int s) {
    return fail(in, EvalStatus::DomainError,
                std::string(domainErrText(DomainErr::Uninit)) + " " + p.slots[s].name);
  };
  for (size_t pc = 0; pc < n; ++pc) {
    const Instr& in = p.code[pc];
    switch (in.op) {
      case Op::Const: val[pc] = T::constant(in.imm); break;
      case Op::Input:
        val[pc] =
            T::input(in.ia >= 0 && static_cast<size_t>(in.ia) < x.size() ? x[in.ia] : 0.0, in.ia);
        break;
      case Op::Param:
        val[pc] = T::constant(
            in.ia >= 0 && static_cast<size_t>(in.ia) < params.size() ? params[in.ia] : 0.0);
        break;
      case Op::LoadVar:
        if (!init[in.ia]) return uninit(in, in.ia);
        val[pc] = slot[in.ia];
        break;
      case Op::StoreVar:
        slot[in.ia] = val[in.a];
        init[in.ia] = 1;
        break;
      case Op::LoadIdx: {
        int e = elementIndex(T::value(val[in.a]), in.ib);
        if (e < 0) return fail(in, EvalStatus::DomainError, domainErrText(DomainErr::IndexRange));
        if (!init[in.ia + e]) return uninit(in, in.ia + e);
        val[pc] = slot[in.ia + e];
        break;
      }
      case Op::StoreIdx: {
        int e = elementIndex(T::value(val[in.a]), in.ib);
        if (e < 0) return fail(in, EvalStatus::DomainError, domainErrText(DomainErr::IndexRange));
        slot[in.ia + e] = val[in.b];
        init[in.ia + e] = 1;
        break;
      }
      case Op::If:
        if (!hfTruth(T::value(val[in.a]))) pc = match[pc];  // to Else or EndIf, then past it
        break;
      case Op::Else: pc = match[pc]; break;  // end of the then-part: past the EndIf
      case Op::EndIf: break;
      case Op::Loop: counters[pc] = 0; break;
      case Op::LoopTest:
        if (!hfTruth(T::value(val[in.a]))) {
          pc = match[pc];  // past the EndLoop
        } else {
          int loop = match[match[pc]];
          int cap = loopCapOf(p, loop);
          if (++counters[loop] > loopIterationLimit(p.code[loop], cap))
            return fail(in, EvalStatus::LoopCap,
                        "loop iteration cap " + std::to_string(cap) + " reached");
        }
        break;
      case Op::EndLoop: pc = match[pc]; break;  // back to the Loop, then past it
      case Op::Neg:
      case Op::Add:
      case Op::Sub:
      case Op::Mul:
      case Op::Div:
      case Op::Pow:
      case Op::Square:
      case Op::Sqrt:
      case Op::Exp:
      case Op::Log:
      case Op::Log10:
      case Op::Sin:
      case Op::Cos:
      case Op::Tan:
      case Op::Asin:
      case Op::Acos:
      case Op::Atan:
      case Op::Atan2:
      case Op::Sinh:
      case Op::Cosh:
      case Op::Tanh:
      case Op::Abs:
      case Op::Min:
      case Op::Max:
      case Op::Floor:
      case Op::Ceil:
      case Op::Trunc:
      case Op::Frac:
      case Op::Round:
      case Op::Fmod:
      case Op::ROr:
      case Op::RAnd:
      case Op::RSub:
      case Op::Lt:
      case Op::Le:
      case Op::Gt:
      case Op::Ge:
      case Op::EqEps:
      case Op::NeEps:
      case Op::And:
      case Op::Or:
      case Op::Not:
      case Op::Select:
      case Op::ZeroSetHint: {
        DomainErr err = DomainErr::None;
        const int ar = ctl.arity[pc];
        const V zero = T::constant(0.0);
        val[pc] = T::op(in.op, ar > 0 ? val[in.a] : zero, ar > 1 ? val[in.b] : zero,
                        ar > 2 ? val[in.c] : zero, err);
        if (err != DomainErr::None) return fail(in, EvalStatus::DomainError, domainErrText(err));
        break;
      }
    }
  }
  return EvalStatus::Ok;
}

}  // namespace hfc::strict
