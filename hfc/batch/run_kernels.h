// The tape interpreter, compiled once per ISA (define BATCH_ISA to the namespace first).
// Each tape instruction runs a tight loop over the kChunk lanes of its registers. Control flow
// is masked: If computes the then/else lane masks and skips a part no lane takes; Loop runs
// while any lane is active, up to its cap; only stores are blended by the current mask, pure
// ops compute every lane (inactive lanes hold values nobody reads).
#pragma once

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>

#include "hfc/batch/batch_evaluator.h"
#include "hfc/batch/run_tape.h"
#include "hfc/batch/simd_prims.h"

namespace hfc::batch::BATCH_ISA {

namespace {

inline float hfRoundF(float x) {
  float f = std::floor(x);
  return x - f >= 0.5f ? f + 1.f : f;
}

// HyperFun '^' in float, one lane (general exponents only; constant ones are specialised).
inline float powLane(float a, float b) {
  if (std::fabs(a) < kEpsF) return b <= kEpsF ? std::numeric_limits<float>::quiet_NaN() : 0.f;
  if (b - std::floor(b) < kEpsF) {
    float nf = std::min(hfRoundF(std::fabs(b)), 1048576.f);
    unsigned n = static_cast<unsigned>(nf);
    float r = 1.f, p = a;
    while (n) {
      if (n & 1) r *= p;
      p *= p;
      n >>= 1;
    }
    return b < 0 ? 1.f / r : r;
  }
  if (a < 0) return std::numeric_limits<float>::quiet_NaN();
  return std::pow(a, b);
}

inline vf vpowGeneral(vf a, vf b) {
  vf r;
  for (int k = 0; k < W; ++k) r[k] = powLane(a[k], b[k]);
  return r;
}
inline vf vfmod(vf a, vf b) {
  vf r;
  for (int k = 0; k < W; ++k) r[k] = std::fmod(a[k], b[k]);
  return r;
}

// a^n, n >= 0 uniform, by repeated squaring; flags bit0: reciprocal, bit1: |a| < eps is NaN.
inline vf vpowInt(vf a, unsigned n, int flags) {
  vf r = splat(1.f), p = a;
  while (n) {
    if (n & 1) r *= p;
    n >>= 1;
    if (n) p *= p;
  }
  if (flags & 1) r = 1.f / r;
  vf small = (flags & 2) ? splat(std::numeric_limits<float>::quiet_NaN()) : splat(0.f);
  return vabs(a) < kEpsF ? small : r;
}

inline vf vpowReal(vf a, float b) {
  vf r = vpowf(a, splat(b));
  r = a < 0.f ? splat(std::numeric_limits<float>::quiet_NaN()) : r;
  vf small = b <= kEpsF ? splat(std::numeric_limits<float>::quiet_NaN()) : splat(0.f);
  return vabs(a) < kEpsF ? small : r;
}

// R-functions without cancellation. Where a + b and the root nearly cancel (a union with
// a + b < 0, an intersection with a + b > 0), the naive sum keeps only the rounding error of
// the larger operand: a union of a surface with a far-away piece whose value is -8000 has
// its zero set quantised to 2^-10 in f. There the same value is -2ab / (root - (a + b)) for
// the union and 2ab / (root + (a + b)) for the intersection, exact but for rounding.
// The divide is skipped where no lane of the vector needs it: it costs about as much as the
// rest of the R-function, and the lanes' values are the same either way.
inline vf rOr(vf a, vf b) {
  const vf s = a + b, r = vsqrt(a * a + b * b);
  const vi direct = s >= 0.f;
  if (all(direct)) return s + r;
  return direct ? s + r : (-2.f * a * b) / (r - s);
}
inline vf rAnd(vf a, vf b) {
  const vf s = a + b, r = vsqrt(a * a + b * b);
  const vi direct = s <= 0.f;
  if (all(direct)) return s - r;
  return direct ? s - r : (2.f * a * b) / (r + s);
}
inline vf rSub(vf a, vf b) {
  const vf s = a - b, r = vsqrt(a * a + b * b);
  const vi direct = s <= 0.f;
  if (all(direct)) return s - r;
  return direct ? s - r : (-2.f * a * b) / (r + s);
}

// The op tables, one row per op, kept as written.
// clang-format off
#define HFB_UNARY_OPS(X) \
  X(Copy, a) \
  X(Neg, -a) \
  X(Square, a * a) \
  X(Sqrt, vsqrt(a)) \
  X(Exp, vexp(a)) \
  X(Log, vlog(a)) \
  X(Log10, vlog10(a)) \
  X(Sin, vsin(a)) \
  X(Cos, vcos(a)) \
  X(Tan, vtan(a)) \
  X(Asin, vasin(a)) \
  X(Acos, vacos(a)) \
  X(Atan, vatan(a)) \
  X(Sinh, vsinh(a)) \
  X(Cosh, vcosh(a)) \
  X(Tanh, vtanh(a)) \
  X(Abs, vabs(a)) \
  X(Floor, vfloor(a)) \
  X(Ceil, vceil(a)) \
  X(Trunc, vtrunc(a)) \
  X(Frac, a - vtrunc(a)) \
  X(Round, vhfround(a)) \
  X(Not, b2f(~truth(a))) \
  X(ZeroSetHint, a) \
  X(PowInt, vpowInt(a, static_cast<unsigned>(in.i0), in.i1))
#define HFB_BINARY_OPS(X) \
  X(Add, a + b) \
  X(Sub, a - b) \
  X(Mul, a * b) \
  X(Div, a / b) \
  X(Pow, vpowGeneral(a, b)) \
  X(Atan2, vatan2(a, b)) \
  X(Min, vmin(a, b)) \
  X(Max, vmax(a, b)) \
  X(Fmod, vfmod(a, b)) \
  X(ROr, rOr(a, b)) \
  X(RAnd, rAnd(a, b)) \
  X(RSub, rSub(a, b)) \
  X(Lt, b2f(a < b)) \
  X(Le, b2f(a <= b)) \
  X(Gt, b2f(a > b)) \
  X(Ge, b2f(a >= b)) \
  X(EqEps, b2f(vabs(a - b) < kEpsF)) \
  X(NeEps, b2f(vabs(a - b) >= kEpsF)) \
  X(And, b2f(truth(a) & truth(b))) \
  X(Or, b2f(truth(a) | truth(b)))
// clang-format on

// Runs the tape over one chunk whose registers are already set up.
template <int CH>
void runChunk(const Tape& t, float* regs, int32_t* masks, bool& capHit, int32_t* capLanes) {
  const TInstr* code = t.code.data();  // ends with the End sentinel (key 0)
  int depth = 0;
  int32_t* M = masks;                          // M + d*CH: lanes active at depth d
  int32_t* E = masks + (t.maxDepth + 1) * CH;  // E + d*CH: lanes of the else-part at depth d
  int iters[64];
  int* iter = t.maxDepth < 64 ? iters : new int[t.maxDepth + 1];
  for (int i = 0; i < CH; i += W) stm(M + i, splati(-1));
#define K(op, mode) (static_cast<int>(LOp::op) * 4 + (mode))
#define PTR(r) (regs + static_cast<size_t>(r) * CH)
#define LOOP for (int i = 0; i < CH; i += W)
// Threaded dispatch (GCC labels as values): every handler ends with its own indirect jump,
// which the branch predictor learns per handler, and the End sentinel (key 0) stops.
#define NEXT goto* H[++pc]
#define UNARY(OP, EXPR)         \
  L_##OP##_0 : {                \
    const float* A = PTR(in.a); \
    float* D = PTR(in.d);       \
    LOOP {                      \
      vf a = ld(A + i);         \
      st(D + i, (EXPR));        \
    }                           \
    NEXT;                       \
  }
#define BINARY(OP, EXPR)               \
  L_##OP##_0 : {                       \
    const float* A = PTR(in.a);        \
    const float* B = PTR(in.b);        \
    float* D = PTR(in.d);              \
    LOOP {                             \
      vf a = ld(A + i), b = ld(B + i); \
      st(D + i, (EXPR));               \
    }                                  \
    NEXT;                              \
  }                                    \
  L_##OP##_1 : {                       \
    const float* A = PTR(in.a);        \
    const vf b = splat(in.fb);         \
    float* D = PTR(in.d);              \
    LOOP {                             \
      vf a = ld(A + i);                \
      st(D + i, (EXPR));               \
    }                                  \
    NEXT;                              \
  }                                    \
  L_##OP##_2 : {                       \
    const vf a = splat(in.fa);         \
    const float* B = PTR(in.b);        \
    float* D = PTR(in.d);              \
    LOOP {                             \
      vf b = ld(B + i);                \
      st(D + i, (EXPR));               \
    }                                  \
    NEXT;                              \
  }
#define REG_UNARY(OP, EXPR)       \
  case LOp::OP:                   \
    tbl[K(OP, 0)] = &&L_##OP##_0; \
    break;
#define REG_BINARY(OP, EXPR)      \
  case LOp::OP:                   \
    tbl[K(OP, 0)] = &&L_##OP##_0; \
    tbl[K(OP, 1)] = &&L_##OP##_1; \
    tbl[K(OP, 2)] = &&L_##OP##_2; \
    break;
  constexpr int kKeys = static_cast<int>(LOp::Count) * 4;
  // Filled once per chunk size under a lock: two threads making their first call at the same
  // time must not both write it (one would read entries the other was resetting, and with a
  // reset End sentinel run past the end of the tape).
  static void* tbl[kKeys];
  static std::atomic<bool> ready{false};
  static std::mutex fillMutex;
  std::unique_lock<std::mutex> fillLock(fillMutex, std::defer_lock);
  if (!ready.load(std::memory_order_acquire)) fillLock.lock();
  if (!ready.load(std::memory_order_acquire)) {
    for (int k = 0; k < kKeys; ++k) tbl[k] = &&L_skip;
    // Every op gets its handlers here or says why it has none, so an op added to ops.def
    // does not compile until the interpreter runs it.
    for (int op = 0; op < static_cast<int>(LOp::Count); ++op) {
      switch (static_cast<LOp>(op)) {
        HFB_UNARY_OPS(REG_UNARY)
        HFB_BINARY_OPS(REG_BINARY)
        case LOp::PowReal: tbl[K(PowReal, 0)] = &&L_PowReal_0; break;
        case LOp::Select:
          tbl[K(Select, 0)] = &&L_Select_0;
          tbl[K(Select, 1)] = &&L_Select_1;
          tbl[K(Select, 2)] = &&L_Select_2;
          tbl[K(Select, 3)] = &&L_Select_3;
          break;
        case LOp::Bcast: tbl[K(Bcast, 0)] = &&L_Bcast_0; break;
        case LOp::StoreVar:
          tbl[K(StoreVar, 0)] = &&L_StoreVar_0;
          tbl[K(StoreVar, 1)] = &&L_StoreVar_1;
          tbl[K(StoreVar, 2)] = &&L_StoreVar_2;
          tbl[K(StoreVar, 3)] = &&L_StoreVar_3;
          break;
        case LOp::LoadIdx: tbl[K(LoadIdx, 0)] = &&L_LoadIdx_0; break;
        case LOp::StoreIdx:
          tbl[K(StoreIdx, 0)] = &&L_StoreIdx_0;
          tbl[K(StoreIdx, 1)] = &&L_StoreIdx_1;
          break;
        case LOp::If: tbl[K(If, 0)] = &&L_If_0; break;
        case LOp::Else: tbl[K(Else, 0)] = &&L_Else_0; break;
        case LOp::EndIf: tbl[K(EndIf, 0)] = &&L_EndIf_0; break;
        case LOp::Loop: tbl[K(Loop, 0)] = &&L_Loop_0; break;
        case LOp::LoopTest: tbl[K(LoopTest, 0)] = &&L_LoopTest_0; break;
        case LOp::EndLoop: tbl[K(EndLoop, 0)] = &&L_EndLoop_0; break;
        case LOp::Const: tbl[0] = &&L_end; break;  // never reaches a tape: its key marks the end
        case LOp::Input: break;    // skipped: runTapeCh loads the coordinates before the chunk
        case LOp::Param: break;    // parameters are immediates in a tape
        case LOp::LoadVar: break;  // encoded as a Copy from the slot's register
        case LOp::Count: break;
      }
    }
    ready.store(true, std::memory_order_release);
  }
  if (fillLock.owns_lock()) fillLock.unlock();
  // Handler addresses resolved once per tape and chunk size: one load less per dispatch.
  std::vector<const void*>& hv = t.handlers[std::countr_zero(static_cast<unsigned>(CH)) & 7];
  if (hv.size() != t.code.size()) {
    hv.resize(t.code.size());
    for (size_t i = 0; i < t.code.size(); ++i) hv[i] = tbl[t.code[i].key];
  }
  const void* const* H = hv.data();
  int pc = 0;
  goto* H[0];
  {
#define in (code[pc])
    HFB_UNARY_OPS(UNARY)
    HFB_BINARY_OPS(BINARY)
  L_PowReal_0 : {
    const float* A = PTR(in.a);
    float* D = PTR(in.d);
    LOOP st(D + i, vpowReal(ld(A + i), in.fb));
    NEXT;
  }
  L_Select_0:
  L_Select_1:
  L_Select_2:
  L_Select_3 : {
    const float* C = PTR(in.a);
    const float* B = PTR(in.b);
    const float* Z = PTR(in.c);
    const int mode = in.key & 3;
    const vf bi = splat(in.fa), ci = splat(in.fb);
    float* D = PTR(in.d);
    LOOP {
      vf b = (mode & 1) ? bi : ld(B + i);
      vf c = (mode & 2) ? ci : ld(Z + i);
      st(D + i, blend(truth(ld(C + i)), b, c));
    }
    NEXT;
  }
  L_Bcast_0 : {
    float* D = PTR(in.d);
    const vf v = splat(in.fa);
    LOOP st(D + i, v);
    NEXT;
  }
  L_StoreVar_0:
  L_StoreVar_1 : {
    float* D = PTR(in.d);
    const float* A = PTR(in.a);
    const vf v = splat(in.fa);
    const bool imm = in.key & 1;
    LOOP st(D + i, imm ? v : ld(A + i));
    NEXT;
  }
  L_StoreVar_2:
  L_StoreVar_3 : {
    float* D = PTR(in.d);
    const float* A = PTR(in.a);
    const int32_t* m = M + depth * CH;
    const vf v = splat(in.fa);
    const bool imm = in.key & 1;
    LOOP st(D + i, blend(ldm(m + i), imm ? v : ld(A + i), ld(D + i)));
    NEXT;
  }
  L_LoadIdx_0 : {
    const float* A = PTR(in.a);
    float* D = PTR(in.d);
    for (int j = 0; j < CH; ++j) {
      float e = hfRoundF(A[j]);
      D[j] = e >= 1.f && e <= static_cast<float>(in.i1)
                 ? regs[static_cast<size_t>(in.i0 + static_cast<int>(e) - 1) * CH + j]
                 : std::numeric_limits<float>::quiet_NaN();
    }
    NEXT;
  }
  L_StoreIdx_0:
  L_StoreIdx_1 : {
    const float* A = PTR(in.a);
    const float* B = PTR(in.b);
    const int32_t* m = M + depth * CH;
    const bool imm = in.key & 1;
    for (int j = 0; j < CH; ++j) {
      if (!m[j]) continue;
      float e = hfRoundF(A[j]);
      if (e >= 1.f && e <= static_cast<float>(in.i1))
        regs[static_cast<size_t>(in.i0 + static_cast<int>(e) - 1) * CH + j] = imm ? in.fb : B[j];
    }
    NEXT;
  }
  L_If_0 : {
    const float* C = PTR(in.a);
    const int32_t* m = M + depth * CH;
    int32_t* mt = M + (depth + 1) * CH;
    int32_t* me = E + (depth + 1) * CH;
    vi acc = splati(0);
    LOOP {
      vi t = truth(ld(C + i)), p = ldm(m + i);
      vi thenM = p & t;
      stm(mt + i, thenM);
      stm(me + i, p & ~t);
      acc |= thenM;
    }
    ++depth;
    if (!any(acc)) pc = in.i0 - 1;  // to the Else (or EndIf), which runs next
    NEXT;
  }
  L_Else_0 : {
    int32_t* mt = M + depth * CH;
    const int32_t* me = E + depth * CH;
    vi acc = splati(0);
    LOOP {
      vi e = ldm(me + i);
      stm(mt + i, e);
      acc |= e;
    }
    if (!any(acc)) pc = in.i0 - 1;  // to the EndIf
    NEXT;
  }
  L_EndIf_0:
    --depth;
    NEXT;
  L_Loop_0 : {
    ++depth;
    std::memcpy(M + depth * CH, M + (depth - 1) * CH, CH * sizeof(int32_t));
    iter[depth] = 0;
    NEXT;
  }
  L_LoopTest_0 : {
    const float* C = PTR(in.a);
    int32_t* m = M + depth * CH;
    vi acc = splati(0);
    LOOP {
      vi v = ldm(m + i) & truth(ld(C + i));
      stm(m + i, v);
      acc |= v;
    }
    bool leave = !any(acc);
    if (!leave && ++iter[depth] > code[code[in.i0].i0].i1) {
      capHit = true;  // the lanes still looping have no value
      for (int j = 0; j < CH; ++j) capLanes[j] |= m[j];
      leave = true;
    }
    if (leave) {
      --depth;
      pc = in.i0;  // past the EndLoop
    }
    NEXT;
  }
  L_EndLoop_0:
    pc = in.i0;
    NEXT;  // back to the top of the body
  L_skip:
    NEXT;
#undef in
  }
L_end:
#undef BINARY
#undef UNARY
#undef REG_BINARY
#undef REG_UNARY
#undef NEXT
#undef LOOP
#undef PTR
#undef K
  if (iter != iters) delete[] iter;
}

template <int CH>
void runTapeCh(const Tape& t, RunArgs& args) {
  static_assert(CH % W == 0, "chunk must be a multiple of the vector width");
  alignas(64) float pad[3][CH];
  alignas(64) int32_t capLanes[CH] = {};  // lanes stopped at a loop cap in this chunk
  for (int base = 0; base < args.n; base += CH) {
    const int cnt = std::min(CH, args.n - base);
    for (const TInstr& in : t.code) {  // inputs are always at the top of the tape
      if (static_cast<LOp>(in.key >> 2) != LOp::Input) break;
      float* D = args.regs + static_cast<size_t>(in.d) * CH;
      const float* src = args.in[in.i0];
      if (!src) {
        std::memset(D, 0, CH * sizeof(float));
      } else if (cnt == CH) {
        for (int i = 0; i < CH; i += W) st(D + i, ldu(src + base + i));
      } else {
        std::memcpy(pad[in.i0], src + base, cnt * sizeof(float));
        std::fill(pad[in.i0] + cnt, pad[in.i0] + CH, 0.f);
        std::memcpy(D, pad[in.i0], CH * sizeof(float));
      }
    }
    for (uint16_t r : t.zeroRegs)
      std::memset(args.regs + static_cast<size_t>(r) * CH, 0, CH * sizeof(float));
    bool capped = false;
    runChunk<CH>(t, args.regs, args.masks, capped, capLanes);
    for (size_t k = 0; k < t.outputs.size(); ++k) {
      float* o = args.outs[k];
      if (!o) continue;
      const TOutput& to = t.outputs[k];
      if (to.reg < 0) {
        std::fill(o + base, o + base + cnt, to.imm);
      } else {
        std::memcpy(o + base, args.regs + static_cast<size_t>(to.reg) * CH, cnt * sizeof(float));
      }
      if (capped && static_cast<int>(k) < t.valueOutputs)
        for (int j = 0; j < cnt; ++j)
          if (capLanes[j]) o[base + j] = loopCapNaN();
    }
    if (capped) {
      args.capHit = true;
      std::fill(capLanes, capLanes + CH, 0);
    }
  }
}

}  // namespace

void runTape(const Tape& t, RunArgs& args) {
  switch (args.chunk) {
    case 16: runTapeCh<16>(t, args); break;
    case 64: runTapeCh<64>(t, args); break;
    case 256: runTapeCh<256>(t, args); break;
    case 512: runTapeCh<512>(t, args); break;
    default: runTapeCh<128>(t, args); break;
  }
}

}  // namespace hfc::batch::BATCH_ISA
