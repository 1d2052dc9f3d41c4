// TapePruner and CellTapes (cell_tapes.h): contexts by a backward pass over the IR, one
// interval pass per cell recording every value's enclosure, the choices from those, and the
// pruned programs by operand substitution and dead-code elimination.
#include "hfc/methods/cell_tapes.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>
#include <unordered_map>

#include "hfc/eval/interval_math.h"
#include "hfc/methods/cell_block.h"
#include "hfc/passes/passes.h"

namespace hfc {

namespace {

constexpr double kMargin = 1e-4;  // relative, as the sign grid's: the float values agree

double magnitude(const Interval& a) {
  double m = 0;
  for (double e : {a.lo, a.hi})
    if (std::isfinite(e)) m = std::max(m, std::fabs(e));
  return m;
}
bool negative(const Interval& a) { return !a.empty() && a.hi < -kMargin * (1 + magnitude(a)); }
bool positive(const Interval& a) { return !a.empty() && a.lo > kMargin * (1 + magnitude(a)); }
bool below(const Interval& a, const Interval& b) {
  return !a.empty() && !b.empty() &&
         a.hi < b.lo - kMargin * (1 + std::max(magnitude(a), magnitude(b)));
}

bool isPrunableOp(Op op) {
  return op == Op::Min || op == Op::Max || op == Op::ROr || op == Op::RAnd || op == Op::RSub ||
         op == Op::Select;
}

// An addend x of y that float addition never sees: |x| below 2^-30 of |y|'s smallest magnitude
// (round to nearest returns y exactly once |x| is below half an ulp of y, 2^-25 |y|; the
// rest is room for the float values' rounding against the enclosures).
constexpr double kNegligible = 0x1p-30;
bool negligible(const Interval& x, const Interval& y) {
  if (x.empty() || y.empty() || !std::isfinite(x.lo) || !std::isfinite(x.hi)) return false;
  const double yMin = y.lo > 0 ? y.lo : (y.hi < 0 ? -y.hi : 0.0);
  return std::isfinite(yMin) && std::max(-x.lo, x.hi) < kNegligible * yMin;
}

// An add or subtract of an exponential: where its magnitude falls below 2^-30 of the other
// operand's, the sum is the other operand bit for bit (a log-sum-exp blend far from one of its
// shapes). Only these are analysed: sums of other terms rarely differ by 2^30 over a cell.
// The value is exact but the gradient is not (a component of the dropped operand's gradient
// may exceed the kept one's), so only the search's tapes (with sign choices) take them.
bool isExpSum(const Program& p, const Instr& in) {
  if (in.op != Op::Add && in.op != Op::Sub) return false;
  return p.code[in.b].op == Op::Exp || (in.op == Op::Add && p.code[in.a].op == Op::Exp);
}

// Whether an op may raise a point-mode domain error somewhere in the box of its operands.
bool mayFail(Op op, const Interval& a, const Interval& b) {
  if (op == Op::Div) return !(b.lo >= kEps || b.hi <= -kEps);
  if (op == Op::Sqrt) return !(a.lo >= 0);
  if (op == Op::Log || op == Op::Log10) return !(a.lo > 0);
  if (op == Op::Asin || op == Op::Acos) return !(a.lo >= -1 && a.hi <= 1);
  if (op == Op::Pow)  // integral exponents >= 1 never fail (hfPow)
    return !(b.lo == b.hi && b.lo >= 1 && b.lo == std::floor(b.lo));
  if (op == Op::Tan || op == Op::Fmod) return true;
  return a.empty() || b.empty();
}

// Whether the float evaluators may leave float's range in the box (docs/ray_methods.md,
// "Float overflow"): they then compute inf or NaN there, so no choice may rest on that value,
// else a pruned tape would have a value where the full one has none. Half FLT_MAX leaves room
// for float rounding.
bool beyondFloat(const Interval& v, double limit = 0.5 * 3.4028234663852886e38) {
  return !v.empty() && !(v.lo >= -limit && v.hi <= limit);
}
// The R-functions square their operands (a^2 + b^2) in float: past about 1.3e19 that is inf
// and the result NaN, whatever the result's own size.
bool rfunctionBeyondFloat(Op op, const Interval& a, const Interval& b) {
  if (op != Op::ROr && op != Op::RAnd && op != Op::RSub) return false;
  constexpr double kSquareSafe = 9.2e18;  // a^2 + b^2 <= FLT_MAX / 2 there
  return beyondFloat(a, kSquareSafe) || beyondFloat(b, kSquareSafe);
}

}  // namespace

TapePruner::TapePruner(const Program& p, bool signChoices) : prog_(p) {
  const int n = static_cast<int>(p.code.size());
  inRegion_.assign(n, 0);
  int depth = 0;
  for (int i = 0; i < n; ++i) {
    const Op op = p.code[i].op;
    if (op == Op::EndIf || op == Op::EndLoop) --depth;
    inRegion_[i] = depth > 0 || op == Op::Else;
    if (op == Op::If || op == Op::Loop) ++depth;
  }
  // Contexts, from the uses backwards: 0 unused, 1 sign only, 2 value.
  std::vector<uint8_t> ctx(n, 0);
  if (p.result >= 0) ctx[p.result] = 1;
  auto give = [&](ValueId v, uint8_t c) {
    if (v >= 0 && v < n) ctx[v] = std::max(ctx[v], c);
  };
  for (int i = n - 1; i >= 0; --i) {
    const Instr& in = p.code[i];
    const int ar = opInfo(in.op).arity;
    const bool valueUse = inRegion_[i] || opInfo(in.op).kind != OpKind::Pure;
    if (valueUse) {
      if (ar > 0) give(in.a, 2);
      if (ar > 1) give(in.b, 2);
      if (ar > 2) give(in.c, 2);
      continue;
    }
    const uint8_t c = ctx[i];
    if (c == 0) continue;
    const Op op = in.op;
    if (op == Op::Min || op == Op::Max || op == Op::ROr || op == Op::RAnd || op == Op::RSub) {
      give(in.a, c), give(in.b, c);
    } else if (op == Op::Neg || op == Op::ZeroSetHint) {
      give(in.a, c);
    } else if (op == Op::Select) {
      give(in.a, 2), give(in.b, c), give(in.c, c);
    } else if (op == Op::Mul) {
      const bool aPos = p.code[in.a].op == Op::Const && p.code[in.a].imm > 0;
      const bool bPos = p.code[in.b].op == Op::Const && p.code[in.b].imm > 0;
      give(in.a, bPos ? c : 2), give(in.b, aPos ? c : 2);
    } else {
      if (ar > 0) give(in.a, 2);
      if (ar > 1) give(in.b, 2);
      if (ar > 2) give(in.c, 2);
    }
  }
  sign_.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    sign_[i] = signChoices && ctx[i] == 1;
    if (ctx[i] != 0 && !inRegion_[i] &&
        (isPrunableOp(p.code[i].op) || (signChoices && isExpSum(p, p.code[i]))))
      prunable_.push_back(i);
  }
}

int TapePruner::removableOps() const {
  const Program& p = prog_;
  const int n = static_cast<int>(p.code.size());
  std::vector<uint8_t> reach(n, 0);
  std::vector<ValueId> stack;
  for (int i : prunable_) {
    const Instr& in = p.code[i];
    const bool choosable = in.op == Op::Min || in.op == Op::Max || in.op == Op::Select ||
                           in.op == Op::Add || in.op == Op::Sub || sign_[i];
    if (!choosable) continue;
    // an exponential sum drops only its exponential operand(s)
    const bool expSum = in.op == Op::Add || in.op == Op::Sub;
    if (in.op != Op::Select && (!expSum || p.code[in.a].op == Op::Exp)) stack.push_back(in.a);
    if (!expSum || p.code[in.b].op == Op::Exp) stack.push_back(in.b);
    if (in.op == Op::Select) stack.push_back(in.c);
  }
  int count = 0;
  while (!stack.empty()) {
    const ValueId v = stack.back();
    stack.pop_back();
    if (v < 0 || v >= n || reach[v]) continue;
    reach[v] = 1;
    const Instr& in = p.code[v];
    const OpInfo& info = opInfo(in.op);
    if (info.kind == OpKind::Pure && info.arity > 0 && in.op != Op::ZeroSetHint) ++count;
    const int ar = in.op == Op::ZeroSetHint ? 1 : info.arity;
    if (ar > 0) stack.push_back(in.a);
    if (ar > 1) stack.push_back(in.b);
    if (ar > 2) stack.push_back(in.c);
  }
  return count;
}

void TapePruner::choose(const Interval box[3], std::span<const double> params,
                        uint8_t* choice) const {
  const Program& p = prog_;
  const int n = static_cast<int>(p.code.size());
  thread_local std::vector<Interval> val;
  thread_local std::vector<uint8_t> fails;
  val.resize(n);
  fails.resize(n);
  for (int i = 0; i < n; ++i) {
    const Instr& in = p.code[i];
    const OpInfo& info = opInfo(in.op);
    if (inRegion_[i] || info.kind != OpKind::Pure) {
      val[i] = iv::entire();
      fails[i] = 1;
      continue;
    }
    if (in.op == Op::Const) {
      val[i] = iv::point(in.imm), fails[i] = beyondFloat(val[i]);
    } else if (in.op == Op::Input) {
      val[i] = in.ia >= 0 && in.ia < 3 ? box[in.ia] : iv::point(0), fails[i] = 0;
    } else if (in.op == Op::Param) {
      val[i] =
          iv::point(in.ia >= 0 && static_cast<size_t>(in.ia) < params.size() ? params[in.ia] : 0.0);
      fails[i] = beyondFloat(val[i]);
    } else {
      const Interval zero = iv::point(0);
      const Interval a = info.arity > 0 ? val[in.a] : zero;
      const Interval b = info.arity > 1 ? val[in.b] : zero;
      const Interval c = info.arity > 2 ? val[in.c] : zero;
      val[i] = iv::pureOp(in.op, a, b, c);
      bool f = mayFail(in.op, a, b) || val[i].empty() || beyondFloat(val[i]) ||
               rfunctionBeyondFloat(in.op, a, b);
      if (info.arity > 0) f |= fails[in.a] != 0;
      if (info.arity > 1) f |= fails[in.b] != 0;
      if (info.arity > 2) f |= fails[in.c] != 0;
      fails[i] = f;
    }
  }
  for (size_t k = 0; k < prunable_.size(); ++k) {
    const int i = prunable_[k];
    const Instr& in = p.code[i];
    uint8_t ch = 0;
    if (in.op == Op::Select) {
      if (!fails[in.a]) {
        const iv::Truth t = iv::truth(val[in.a]);
        ch = t == iv::kTrue ? 2 : (t == iv::kFalse ? 3 : 0);
      }
      choice[k] = ch;
      continue;
    }
    const Interval &a = val[in.a], &b = val[in.b];
    if (fails[in.a] || fails[in.b] || rfunctionBeyondFloat(in.op, a, b)) {
      choice[k] = 0;
      continue;
    }
    const bool s = sign_[i];
    const Op op = in.op;
    if (op == Op::Add || op == Op::Sub) {  // exact: the negligible exponential drops out
      if (p.code[in.b].op == Op::Exp && negligible(b, a))
        ch = 1;
      else if (op == Op::Add && p.code[in.a].op == Op::Exp && negligible(a, b))
        ch = 2;
    } else if (op == Op::Min) {
      if (below(a, b))
        ch = 1;
      else if (below(b, a))
        ch = 2;
      else if (s)
        ch = negative(a) || positive(b) ? 1 : (negative(b) || positive(a) ? 2 : 0);
    } else if (op == Op::Max) {
      if (below(a, b))
        ch = 2;
      else if (below(b, a))
        ch = 1;
      else if (s)
        ch = positive(a) || negative(b) ? 1 : (positive(b) || negative(a) ? 2 : 0);
    } else if (op == Op::ROr && s) {
      ch = negative(b) || positive(a) ? 1 : (negative(a) || positive(b) ? 2 : 0);
    } else if (op == Op::RAnd && s) {
      ch = positive(b) || negative(a) ? 1 : (positive(a) || negative(b) ? 2 : 0);
    } else if (op == Op::RSub && s) {  // a & -b: negative where a or -b is
      ch = negative(b) || negative(a) ? 1 : 0;
    }
    choice[k] = ch;
  }
}

Program TapePruner::prune(const uint8_t* choice) const {
  const int n = static_cast<int>(prog_.code.size());
  std::vector<ValueId> rep(n);
  for (int i = 0; i < n; ++i) rep[i] = i;
  for (size_t k = 0; k < prunable_.size(); ++k) {
    if (!choice[k]) continue;
    const Instr& in = prog_.code[prunable_[k]];
    const ValueId s = choice[k] == 1 ? in.a : (choice[k] == 2 ? in.b : in.c);
    rep[prunable_[k]] = rep[s];
  }
  // What the result needs. Straight-line pure code is copied compactly; anything else (a
  // load, a region) goes through the general dead-code pass.
  std::vector<uint8_t> live(n, 0);
  std::vector<ValueId> stack;
  bool general = prog_.result < 0;
  if (!general) stack.push_back(rep[prog_.result]);
  while (!stack.empty() && !general) {
    const ValueId v = stack.back();
    stack.pop_back();
    if (live[v]) continue;
    live[v] = 1;
    const Instr& in = prog_.code[v];
    const OpInfo& info = opInfo(in.op);
    if (inRegion_[v] || info.kind != OpKind::Pure) general = true;
    const int ar = in.op == Op::ZeroSetHint ? 1 : info.arity;
    if (ar > 0) stack.push_back(rep[in.a]);
    if (ar > 1) stack.push_back(rep[in.b]);
    if (ar > 2) stack.push_back(rep[in.c]);
  }
  Program p;
  p.file = prog_.file, p.objectName = prog_.objectName;
  p.xDim = prog_.xDim, p.aDim = prog_.aDim, p.sDim = prog_.sDim, p.loopCap = prog_.loopCap;
  if (general) {
    p = prog_;
    for (Instr& in : p.code) {
      const int ar = opInfo(in.op).arity;
      if (ar > 0 && in.a >= 0) in.a = rep[in.a];
      if (ar > 1 && in.b >= 0) in.b = rep[in.b];
      if (ar > 2 && in.c >= 0) in.c = rep[in.c];
    }
    if (p.result >= 0) p.result = rep[p.result];
    p.attrSlots.clear();  // a pruned program gives f only: attributes use the full one
    eliminateDeadCode(p, false);
    return p;
  }
  std::vector<ValueId> id(n, kNoValue);
  for (int i = 0; i < n; ++i) {
    if (!live[i]) continue;
    Instr in = prog_.code[i];
    const int ar = opInfo(in.op).arity;
    if (ar > 0) in.a = id[rep[in.a]];
    if (ar > 1) in.b = in.op == Op::ZeroSetHint ? in.a : id[rep[in.b]];
    if (ar > 2) in.c = id[rep[in.c]];
    id[i] = static_cast<ValueId>(p.code.size());
    p.code.push_back(in);
  }
  p.result = id[rep[prog_.result]];
  return p;
}

int evaluationOps(const Program& program) {
  Program full = program;
  full.attrSlots.clear();
  eliminateDeadCode(full, false);
  return TapePruner::opCount(full);
}

// A byte string that is the same exactly for the same program (the class key).
static std::string programKey(const Program& p) {
  std::string k;
  k.reserve(p.code.size() * 24 + 8);
  auto put = [&k](const void* v, size_t n) { k.append(static_cast<const char*>(v), n); };
  for (const Instr& in : p.code) {
    put(&in.op, sizeof in.op), put(&in.a, sizeof in.a), put(&in.b, sizeof in.b);
    put(&in.c, sizeof in.c), put(&in.ia, sizeof in.ia), put(&in.ib, sizeof in.ib);
    put(&in.imm, sizeof in.imm);
  }
  put(&p.result, sizeof p.result);
  return k;
}

int TapePruner::opCount(const Program& p) {
  int n = 0;
  for (const Instr& in : p.code) {
    const OpInfo& info = opInfo(in.op);
    if (info.kind == OpKind::Pure && info.arity > 0 && in.op != Op::ZeroSetHint) ++n;
  }
  return n;
}

namespace {

// SignGrid::cellCoord written with unconditional comparisons (max, min, truncation), so that
// the loop below if-converts and vectorises: NaN and x <= 0 give 0, x >= n - 1 gives n - 1,
// anything between its floor, as cellCoord does.
inline int clampedCoord(float x, float top) {
  float c = x > 0.0f ? x : 0.0f;
  c = c < top ? c : top;
  return static_cast<int>(c);
}

// The loop of CellTapes::classesAt, cloned per ISA: the class lookup is a gather. Every
// comparison is evaluated (& rather than &&): a conditional one would keep the loop scalar.
__attribute__((target_clones("avx512f", "avx2", "default"))) void classLoop(
    const float* __restrict xs, const float* __restrict ys, const float* __restrict zs, int n,
    const int dims[3], const float lo[3], const float inv[3], const int32_t* __restrict cellClass,
    int32_t* __restrict cls) {
  const float pad = CellTapes::kPad;
  const float ex = dims[0] + pad, ey = dims[1] + pad, ez = dims[2] + pad;
  const float tx = static_cast<float>(dims[0] - 1), ty = static_cast<float>(dims[1] - 1),
              tz = static_cast<float>(dims[2] - 1);
  const int d0 = dims[0], d1 = dims[1];
  const float lx = lo[0], ly = lo[1], lz = lo[2], ix = inv[0], iy = inv[1], iz = inv[2];
  for (int q = 0; q < n; ++q) {
    const float u = (xs[q] - lx) * ix, v = (ys[q] - ly) * iy, w = (zs[q] - lz) * iz;
    const bool inside = (u >= -pad) & (u <= ex) & (v >= -pad) & (v <= ey) & (w >= -pad) & (w <= ez);
    const int i = clampedCoord(u, tx), j = clampedCoord(v, ty), k = clampedCoord(w, tz);
    const int32_t c = cellClass[(k * d1 + j) * d0 + i];
    cls[q] = inside ? c : 0;
  }
}

}  // namespace

void CellTapes::classesAt(const float* xs, const float* ys, const float* zs, int n,
                          int32_t* cls) const {
  if (cellClass_.empty() || programs_.size() == 1) {
    std::fill(cls, cls + n, 0);
    return;
  }
  classLoop(xs, ys, zs, n, dims_, lo_, inv_, cellClass_.data(), cls);
}

namespace {

// The side, in cells, down to which blocks without a wanted cell are analysed: the search
// samples few points there (where a traced proxy's spans run past the grid's), so their
// analysis stops coarser: shikki analyses a tenth more blocks than the wanted ones alone.
constexpr int kFarBlock = 2;

// The analysis runs only where the choices may remove at least 1/kWorthAnalysing of the ops.
constexpr int kWorthAnalysing = 10;

// A block of cells [lo, hi) and the program that is valid over it.
struct Item : CellBlock {
  int program;
};

}  // namespace

// Coarse to fine, as the sign grid's build: each block is analysed with the program its parent
// left (so a level's analysis costs what the pruned programs cost), and split while it holds
// a wanted cell (undecided, or next to one) and is more than one cell.
CellTapes CellTapes::build(const Program& program, std::span<const double> params,
                           const SignGrid& grid, const CellTapeOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  CellTapes t;
  if (grid.empty()) return t;
  const int* d = grid.dims();
  for (int a = 0; a < 3; ++a) {
    t.dims_[a] = d[a];
    t.lo_[a] = grid.lo()[a];
    t.inv_[a] = grid.invCellSize()[a];
  }
  const size_t count = static_cast<size_t>(d[0]) * d[1] * d[2];
  auto index = [&](int i, int j, int k) { return (static_cast<size_t>(k) * d[1] + j) * d[0] + i; };
  t.cellClass_.assign(count, 0);
  t.stats_.fullOps = evaluationOps(program);
  t.programs_.push_back(program);
  t.opCounts_.push_back(t.stats_.fullOps);

  // Wanted cells and a summed-volume table of them (a block holds one when its sum > 0).
  std::vector<uint8_t> want(count, 0);
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        if (grid.at(i, j, k) != CellSign::Unknown) continue;
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const int x = i + dx, y = j + dy, z = k + dz;
              if (x >= 0 && y >= 0 && z >= 0 && x < d[0] && y < d[1] && z < d[2])
                want[index(x, y, z)] = 1;
            }
      }
  const int sx = d[0] + 1, sy = d[1] + 1;
  std::vector<int> sum(static_cast<size_t>(sx) * sy * (d[2] + 1), 0);
  auto S = [&](int i, int j, int k) -> int& {
    return sum[(static_cast<size_t>(k) * sy + j) * sx + i];
  };
  for (int k = 1; k <= d[2]; ++k)
    for (int j = 1; j <= d[1]; ++j)
      for (int i = 1; i <= d[0]; ++i)
        S(i, j, k) = want[index(i - 1, j - 1, k - 1)] + S(i - 1, j, k) + S(i, j - 1, k) +
                     S(i, j, k - 1) - S(i - 1, j - 1, k) - S(i - 1, j, k - 1) - S(i, j - 1, k - 1) +
                     S(i - 1, j - 1, k - 1);
  auto wanted = [&](const Item& b) {
    return S(b.hi[0], b.hi[1], b.hi[2]) - S(b.lo[0], b.hi[1], b.hi[2]) -
               S(b.hi[0], b.lo[1], b.hi[2]) - S(b.hi[0], b.hi[1], b.lo[2]) +
               S(b.lo[0], b.lo[1], b.hi[2]) + S(b.lo[0], b.hi[1], b.lo[2]) +
               S(b.hi[0], b.lo[1], b.lo[2]) - S(b.lo[0], b.lo[1], b.lo[2]) >
           0;
  };

  // Programs met on the way (the classes are the ones cells end with), their pruners and keys.
  std::vector<std::unique_ptr<TapePruner>> pruners;
  std::vector<Program> met;
  std::unordered_map<std::string, int> metIndex;
  met.push_back(program);
  pruners.push_back(std::make_unique<TapePruner>(program, opt.signChoices));
  // Where no choice could remove a tenth of the ops (shikki's exact choices: 4 of 431), the
  // analysis is skipped: every cell keeps the full program.
  if (pruners[0]->removableOps() * kWorthAnalysing < t.stats_.fullOps) {
    t.stats_.classes = 1;
    t.stats_.meanOpsUndecided = t.stats_.fullOps;
    t.stats_.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return t;
  }
  std::vector<int> classOfMet{0};

  std::vector<double> pv(params.begin(), params.end());
  if (pv.empty()) pv.push_back(0.0);
  const int threads = opt.threads > 0
                          ? opt.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // A block's cells take the class of the block's program: a finished cell, or a block with
  // no wanted cell that the search may still sample (a traced proxy's spans are coarser than
  // the grid's cells), which keeps what its parent pruned instead of the full program.
  auto assign = [&](const Item& b) {
    if (classOfMet.size() < met.size()) classOfMet.resize(met.size(), -1);
    int& cls = classOfMet[b.program];
    if (cls < 0) {
      cls = static_cast<int>(t.programs_.size());
      t.programs_.push_back(met[b.program]);
      t.opCounts_.push_back(TapePruner::opCount(t.programs_.back()));
    }
    for (int k = b.lo[2]; k < b.hi[2]; ++k)
      for (int j = b.lo[1]; j < b.hi[1]; ++j)
        for (int i = b.lo[0]; i < b.hi[0]; ++i) t.cellClass_[index(i, j, k)] = cls;
  };
  std::vector<Item> level{Item{{{0, 0, 0}, {d[0], d[1], d[2]}}, 0}}, next;
  std::vector<Program> results;
  std::vector<uint8_t> changed;
  long analysed = 0;
  while (!level.empty()) {
    results.assign(level.size(), Program{});
    changed.assign(level.size(), 0);
    std::atomic<size_t> at{0};
    auto work = [&] {
      std::vector<uint8_t> choice;
      for (size_t q; (q = at.fetch_add(1)) < level.size();) {
        const Item& b = level[q];
        const TapePruner& pr = *pruners[b.program];
        if (pr.prunableCount() == 0) continue;
        Interval box[3];
        for (int a = 0; a < 3; ++a) {
          const double lo = grid.lo()[a], size = grid.cellSize()[a];
          box[a] = {lo + (b.lo[a] - kPad) * size, lo + (b.hi[a] + kPad) * size};
        }
        choice.assign(pr.prunableCount(), 0);
        pr.choose(box, pv, choice.data());
        bool any = false;
        for (uint8_t c : choice) any |= c != 0;
        if (!any) continue;
        results[q] = pr.prune(choice.data());
        changed[q] = 1;
      }
    };
    std::vector<std::thread> pool;
    const int nt = static_cast<int>(std::min<size_t>(threads, level.size()));
    for (int i = 1; i < nt; ++i) pool.emplace_back(work);
    work();
    for (auto& th : pool) th.join();
    analysed += static_cast<long>(level.size());
    // Register the new programs (one pruner each, built in parallel), then split or assign.
    size_t firstNew = met.size();
    std::vector<int> programOf(level.size());
    for (size_t q = 0; q < level.size(); ++q) {
      if (!changed[q]) {
        programOf[q] = level[q].program;
        continue;
      }
      auto [it, added] = metIndex.emplace(programKey(results[q]), static_cast<int>(met.size()));
      if (added) met.push_back(std::move(results[q]));
      programOf[q] = it->second;
    }
    pruners.resize(met.size());
    {
      std::atomic<size_t> at2{firstNew};
      auto build = [&] {
        for (size_t m; (m = at2.fetch_add(1)) < met.size();)
          pruners[m] = std::make_unique<TapePruner>(met[m], opt.signChoices);
      };
      std::vector<std::thread> pool2;
      for (int i = 1; i < threads; ++i) pool2.emplace_back(build);
      build();
      for (auto& th : pool2) th.join();
    }
    next.clear();
    std::vector<CellBlock> halves;
    for (size_t q = 0; q < level.size(); ++q) {
      Item b = level[q];
      b.program = programOf[q];
      const bool single =
          b.hi[0] - b.lo[0] == 1 && b.hi[1] - b.lo[1] == 1 && b.hi[2] - b.lo[2] == 1;
      if (!single) {
        halves.clear();
        splitBlock(b, halves);
        for (const CellBlock& h : halves) {
          Item c{h, b.program};
          // Blocks with no wanted cell are still analysed down to kFarBlock cells a side.
          const int side = std::max({c.hi[0] - c.lo[0], c.hi[1] - c.lo[1], c.hi[2] - c.lo[2]});
          if (side > kFarBlock || wanted(c))
            next.push_back(c);
          else if (c.program != 0)
            assign(c);
        }
        continue;
      }
      assign(b);
    }
    level.swap(next);
  }
  double opsSum = 0;
  long undecided = 0;
  for (size_t c = 0; c < count; ++c)
    if (grid.atIndex(c) == CellSign::Unknown) opsSum += t.opCounts_[t.cellClass_[c]], ++undecided;
  t.stats_.cellsAnalysed = analysed;
  t.stats_.classes = static_cast<int>(t.programs_.size());
  t.stats_.meanOpsUndecided = undecided ? opsSum / undecided : t.stats_.fullOps;
  t.stats_.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return t;
}

}  // namespace hfc
