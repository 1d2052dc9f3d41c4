// mayLeaveFloatRange: the program walked once in interval arithmetic (double) over the box.
// Variables and array elements keep the hull of every value stored to them inside a branch
// or loop (sound for any path); a loop's body is walked again until its variables stop
// growing, and one still growing after a few passes counts as leaving the range.
#include "hfc/methods/float_range.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "hfc/eval/interval_math.h"

namespace hfc {

namespace {

constexpr double kHalfFloatMax = 0.5 * 3.4028234663852886e38;
constexpr double kSquareSafe = 9.2e18;  // a^2 + b^2 <= FLT_MAX / 2 below this
constexpr int kLoopPasses = 8;

bool beyond(const Interval& v, double limit) {
  return !iv::isEmpty(v) && !(v.lo >= -limit && v.hi <= limit);
}

bool sameInterval(const Interval& a, const Interval& b) {
  if (iv::isEmpty(a) || iv::isEmpty(b)) return iv::isEmpty(a) == iv::isEmpty(b);
  return a.lo == b.lo && a.hi == b.hi;
}

// An enclosure unbounded at a pole that no float argument reaches: the float op is finite
// there (log of the least positive float is -103.3, tan of the float nearest pi/2 about
// -2.3e7), so it does not leave the range (as iv::takeOverflow, which counts neither).
void floatReach(Op op, Interval& v) {
  if (iv::isEmpty(v)) return;
  if (op == Op::Log) v.lo = std::max(v.lo, -104.0);
  if (op == Op::Log10) v.lo = std::max(v.lo, -45.0);
  if (op == Op::Tan) v = {std::max(v.lo, -1e8), std::min(v.hi, 1e8)};
}

struct RangeWalk {
  const Program& p;
  const Interval* box;
  std::span<const double> params;
  std::vector<Interval> val, slot;
  std::vector<int> match;  // If/Loop -> its EndIf/EndLoop
  bool left = false;

  void store(int s, const Interval& v, int depth) {
    slot[s] = depth > 0 ? iv::hull(slot[s], v) : v;
  }

  // Walks [from, to); depth > 0 inside a branch or loop.
  void walk(int from, int to, int depth) {
    for (int i = from; i < to && !left; ++i) {
      const Instr& in = p.code[i];
      const OpInfo& info = opInfo(in.op);
      switch (in.op) {
        case Op::Const: val[i] = iv::point(in.imm); break;
        case Op::Input: val[i] = in.ia >= 0 && in.ia < 3 ? box[in.ia] : iv::point(0); break;
        case Op::Param:
          val[i] = iv::point(
              in.ia >= 0 && static_cast<size_t>(in.ia) < params.size() ? params[in.ia] : 0.0);
          break;
        case Op::LoadVar: val[i] = slot[in.ia]; break;
        case Op::StoreVar: store(in.ia, val[in.a], depth); break;
        case Op::LoadIdx: {
          Interval h = slot[in.ia];
          for (int k = 1; k < in.ib; ++k) h = iv::hull(h, slot[in.ia + k]);
          val[i] = h;
          break;
        }
        case Op::StoreIdx:
          for (int k = 0; k < in.ib; ++k) slot[in.ia + k] = iv::hull(slot[in.ia + k], val[in.b]);
          break;
        case Op::If: walk(i + 1, match[i], depth + 1), i = match[i]; break;
        case Op::Loop: {
          for (int pass = 0;; ++pass) {
            const std::vector<Interval> before = slot;
            walk(i + 1, match[i], depth + 1);
            bool grew = false;
            for (size_t s = 0; s < slot.size(); ++s) grew |= !sameInterval(before[s], slot[s]);
            if (!grew || left) break;
            if (pass + 1 == kLoopPasses) {
              left = true;
              break;
            }
          }
          i = match[i];
          break;
        }
        case Op::Else:
        case Op::EndIf:
        case Op::LoopTest:
        case Op::EndLoop: break;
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
          const Interval zero = iv::point(0);
          const int ar = in.op == Op::ZeroSetHint ? 1 : info.arity;
          const Interval a = ar > 0 ? val[in.a] : zero;
          const Interval b = ar > 1 ? val[in.b] : zero;
          const Interval c = ar > 2 ? val[in.c] : zero;
          val[i] = in.op == Op::ZeroSetHint ? a : iv::pureOp(in.op, a, b, c);
          floatReach(in.op, val[i]);
          const bool rfn = in.op == Op::ROr || in.op == Op::RAnd || in.op == Op::RSub;
          if (rfn && (beyond(a, kSquareSafe) || beyond(b, kSquareSafe))) left = true;
          break;
        }
      }
      if (beyond(val[i], kHalfFloatMax)) left = true;
    }
  }
};

}  // namespace

bool mayLeaveFloatRange(const Program& p, const Interval box[3], std::span<const double> params) {
  const int n = static_cast<int>(p.code.size());
  RangeWalk w{p,
              box,
              params,
              std::vector<Interval>(n, iv::point(0)),
              std::vector<Interval>(p.slotCount(), iv::point(0)),
              std::vector<int>(n, -1)};
  std::vector<int> open;
  for (int i = 0; i < n; ++i) {
    const Op op = p.code[i].op;
    if (op == Op::If || op == Op::Loop) open.push_back(i);
    if ((op == Op::EndIf || op == Op::EndLoop) && !open.empty()) {
      w.match[open.back()] = i;
      open.pop_back();
    }
  }
  for (int i = 0; i < n; ++i)
    if (w.match[i] < 0 && (p.code[i].op == Op::If || p.code[i].op == Op::Loop)) return true;
  // x[1..3] start as the box; the other slots as 0 (the evaluators' initial values)
  for (int s = 0, k = 0; s < p.slotCount(); ++s)
    if (p.slots[s].role == SlotRole::X) {
      if (k < 3) w.slot[s] = box[k];
      ++k;
    }
  w.walk(0, n, 0);
  return w.left;
}

bool mayLeaveFloatRange(const Program& p, const float lo[3], const float hi[3],
                        std::span<const double> params) {
  const Interval box[3] = {
      {lo[0] - 1e-2, hi[0] + 1e-2}, {lo[1] - 1e-2, hi[1] + 1e-2}, {lo[2] - 1e-2, hi[2] + 1e-2}};
  std::vector<double> a(std::max<size_t>(p.aDim, params.size()), 0.0);
  std::copy(params.begin(), params.end(), a.begin());
  return mayLeaveFloatRange(p, box, a);
}

bool mayLeaveFloatRangeNear(const Program& p, std::span<const double> point,
                            std::span<const double> params) {
  Interval box[3];
  for (int k = 0; k < 3; ++k) {
    const double x = k < static_cast<int>(point.size()) ? point[k] : 0.0;
    const double pad = 1e-6 * std::max(1.0, std::fabs(x));
    box[k] = {x - pad, x + pad};
  }
  return mayLeaveFloatRange(p, box, params);
}

}  // namespace hfc
