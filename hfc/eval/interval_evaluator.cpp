// The interval evaluator: encloses the strict point semantics over a box. Slots hold
// intervals (an uninitialised slot is the empty interval: reading it is an error everywhere);
// an If whose condition is undecided runs both branches and hulls every slot afterwards; a
// loop runs its lanes' common state while the condition may be true, hulling the state of
// lanes that may leave; reaching the cap with the condition still possibly true (or a state
// that repeats exactly) gives the whole line [-inf, inf] as the result.
#include <algorithm>
#include <cstring>

#include "hfc/eval/control_map.h"
#include "hfc/eval/evaluators.h"
#include "hfc/eval/interval_math.h"
#include "hfc/eval/scratch.h"

namespace hfc {

using iv::I;

struct IntervalEvaluator::Impl {
  const Program prog;
  ControlMap ctl;
  std::vector<int> loopTest;  // per Loop: its LoopTest at the loop's own level, or -1
  int maxDepth = 0;
  bool supported = true;  // false: a LoopTest outside its loop's own level
  explicit Impl(const Program& p) : prog(p), ctl(p), loopTest(p.code.size(), -1) {
    std::vector<int> open;
    for (int i = 0; i < static_cast<int>(p.code.size()); ++i) {
      Op op = p.code[i].op;
      if (op == Op::If || op == Op::Loop) {
        open.push_back(i);
        maxDepth = std::max(maxDepth, static_cast<int>(open.size()));
      } else if (op == Op::EndIf || op == Op::EndLoop) {
        if (!open.empty()) open.pop_back();
      } else if (op == Op::LoopTest) {
        if (open.empty() || p.code[open.back()].op != Op::Loop || loopTest[open.back()] >= 0)
          supported = false;
        else
          loopTest[open.back()] = i;
      }
    }
    for (int i = 0; i < static_cast<int>(p.code.size()); ++i)
      if (p.code[i].op == Op::Loop && loopTest[i] < 0) supported = false;
  }
};

IntervalEvaluator::IntervalEvaluator(const Program& p) : impl_(std::make_unique<Impl>(p)) {}
IntervalEvaluator::~IntervalEvaluator() = default;

namespace {

struct Run {
  const Program& p;
  const ControlMap& ctl;
  const std::vector<int>& loopTest;
  std::span<const Interval> x;
  std::span<const double> params;
  I* val;
  I* scratch;  // 2 slot arrays per nesting depth
  int ns;
  bool capped = false;

  I* save(int depth, int k) { return scratch + (2 * depth + k) * ns; }
  void copy(I* dst, const I* src) { std::copy(src, src + ns, dst); }
  void hullInto(I* dst, const I* src) {
    for (int s = 0; s < ns; ++s) dst[s] = iv::hull(dst[s], src[s]);
  }
  bool same(const I* a, const I* b) {
    for (int s = 0; s < ns; ++s)
      if (!iv::sameInterval(a[s], b[s])) return false;
    return true;
  }

  // Executes instructions [from, to) on the slot state `slot`.
  void exec(int from, int to, I* slot, int depth) {
    for (int pc = from; pc < to && !capped; ++pc) {
      const Instr& in = p.code[pc];
      switch (in.op) {
        case Op::Const:  // a NaN constant (an index the lowering found out of range): no value
          val[pc] = std::isnan(in.imm) ? iv::empty() : iv::point(in.imm);
          break;
        case Op::Input:
          val[pc] = in.ia >= 0 && static_cast<size_t>(in.ia) < x.size() ? x[in.ia] : iv::point(0);
          break;
        case Op::Param:
          val[pc] = iv::point(
              in.ia >= 0 && static_cast<size_t>(in.ia) < params.size() ? params[in.ia] : 0.0);
          break;
        case Op::LoadVar: val[pc] = slot[in.ia]; break;
        case Op::StoreVar: slot[in.ia] = val[in.a]; break;
        case Op::LoadIdx:
        case Op::StoreIdx: {
          const I& idx = val[in.a];
          I r = iv::empty();
          if (!iv::isEmpty(idx)) {
            double lo = std::max(hfRound(idx.lo), 1.0),
                   hi = std::min(hfRound(idx.hi), double(in.ib));
            bool single = lo == hi;
            for (double k = lo; k <= hi; ++k) {
              int s = in.ia + static_cast<int>(k) - 1;
              if (in.op == Op::LoadIdx)
                r = iv::hull(r, slot[s]);
              else
                slot[s] =
                    single ? val[in.b] : iv::hull(slot[s], val[in.b]);  // lanes out of range error
            }
          }
          if (in.op == Op::LoadIdx) val[pc] = r;
          break;
        }
        case Op::If: {
          int elseAt = ctl.match[pc], end = ctl.endIf[pc];
          bool hasElse = p.code[elseAt].op == Op::Else;
          int thenEnd = elseAt, elseFrom = hasElse ? elseAt + 1 : end;
          iv::Truth t = iv::truth(val[in.a]);
          if (t == iv::kTrue) {
            exec(pc + 1, thenEnd, slot, depth + 1);
          } else if (t == iv::kFalse) {
            exec(elseFrom, end, slot, depth + 1);
          } else {
            I* saved = save(depth, 0);
            copy(saved, slot);
            exec(pc + 1, thenEnd, slot, depth + 1);
            I* thenState = save(depth, 1);
            copy(thenState, slot);
            copy(slot, saved);
            exec(elseFrom, end, slot, depth + 1);
            hullInto(slot, thenState);
          }
          pc = end;
          break;
        }
        case Op::Loop: {
          int end = ctl.match[pc], test = loopTest[pc];
          int cap = loopIterationLimit(p.code[pc], loopCapOf(p, pc));
          I* exitHull = save(depth, 0);
          I* head = save(depth, 1);
          std::fill(exitHull, exitHull + ns, iv::empty());
          for (int iter = 0;; ++iter) {
            copy(head, slot);
            exec(pc + 1, test, slot, depth + 1);
            if (capped) return;
            iv::Truth t = iv::truth(val[p.code[test].a]);
            if (iv::isEmpty(val[p.code[test].a])) t = iv::kFalse;  // no lane defined: none goes on
            if (t != iv::kTrue) hullInto(exitHull, slot);
            if (t == iv::kFalse) break;
            if (iter >= cap) {
              capped = true;
              return;
            }
            exec(test + 1, end, slot, depth + 1);
            if (capped) return;
            if (same(head, slot)) {  // the state repeats: the lanes that go on never stop
              capped = true;
              return;
            }
          }
          copy(slot, exitHull);
          pc = end;
          break;
        }
        case Op::Else:
        case Op::EndIf:
        case Op::LoopTest:
        case Op::EndLoop: break;  // not reached: regions are run by If and Loop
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
          const int ar = ctl.arity[pc];
          const I zero = iv::point(0);
          val[pc] = iv::pureOp(in.op, ar > 0 ? val[in.a] : zero, ar > 1 ? val[in.b] : zero,
                               ar > 2 ? val[in.c] : zero);
          break;
        }
      }
    }
  }
};

}  // namespace

Interval IntervalEvaluator::eval(std::span<const Interval> x,
                                 std::span<const double> params) const {
  const Program& p = impl_->prog;
  if (!impl_->supported || p.result < 0) return iv::entire();
  const int n = static_cast<int>(p.code.size()), ns = p.slotCount();
  I* val = threadScratch<I, 0>(n + ns * (1 + 2 * (impl_->maxDepth + 1)));
  I* slot = val + n;
  for (int s = 0; s < ns; ++s)
    slot[s] = p.slots[s].role == SlotRole::S ? iv::point(0) : iv::empty();
  Run run{p, impl_->ctl, impl_->loopTest, x, params, val, slot + ns, ns};
  run.exec(0, n, slot, 0);
  if (run.capped) return iv::entire();
  return val[p.result];
}

Interval IntervalEvaluator::evalSegment(const double origin[3], const double dir[3], Interval t,
                                        std::span<const double> params) const {
  Interval box[3];
  for (int i = 0; i < 3; ++i) {
    double a = origin[i] + t.lo * dir[i], b = origin[i] + t.hi * dir[i];
    box[i] = iv::widen2(std::min(a, b), std::max(a, b));
  }
  return eval(std::span<const Interval>(box, 3), params);
}

}  // namespace hfc
