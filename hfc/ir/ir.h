// The frep IR: one flat instruction list per model, SSA values inside structured regions.
//
// * Every instruction that yields a value is a value; its id is its index in Program::code.
// * Variables (HyperFun scalars, local array elements, the mutable copies of x and s) are
//   numbered slots, read by LoadVar/LoadIdx and written by StoreVar/StoreIdx.
// * Control flow is structured: If/Else/EndIf and Loop/LoopTest/EndLoop bracket regions.
//   An SSA value may be used only in its own region or in regions nested inside it; values
//   flow out of a region only through variable slots.
// * The model's value is Program::result; its attributes s[1..K] are the final contents of
//   Program::attrSlots.
// The op list lives in ops.def (the one table every backend follows).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hfc {

constexpr double kEps = 1e-6;                      // HyperFun EPS (truth, '=', division, '^')
constexpr float kEpsF = static_cast<float>(kEps);  // EPS in float (the batch kernels)
constexpr double kSentinel = -1111111111111.0;     // hfLib's "wrong x size" result
constexpr int kDefaultLoopCap = 100000;            // while-loop iteration cap (configurable)

enum class OpKind : uint8_t { Pure, Memory, Control };

enum class Op : uint8_t {
#define HF_OP(name, arity, kind, text) name,
#include "hfc/ir/ops.def"
#undef HF_OP
};

struct OpInfo {
  const char* name;  // printed name
  int arity;         // value operands used (a, b, c)
  OpKind kind;
};

const OpInfo& opInfo(Op op);
int opCount();
bool hasResult(Op op);  // false for StoreVar, StoreIdx and control ops

// The case of an exhaustive switch for an op that cannot reach it (a memory op in a pure-value
// emitter, say): a bug, thrown as std::logic_error naming the op and `where`.
[[noreturn]] void unexpectedOp(Op op, const char* where);

using ValueId = int32_t;
constexpr ValueId kNoValue = -1;

struct SourceLoc {
  int line = 0;  // 1-based; 0 = unknown
  int col = 0;   // 1-based (a tab counts as one column)
};

struct Instr {
  Op op = Op::Const;
  ValueId a = kNoValue, b = kNoValue, c = kNoValue;  // value operands
  int32_t ia = 0, ib = 0;                            // integer immediates (slot, index, cap)
  double imm = 0.0;                                  // Const value
  SourceLoc loc;                                     // .hf position this came from
};

// Loop.ib of a loop capped at once: proven to run to its cap whenever its first test is true
// (hfc/passes: capRunawayLoops), its body removed. Its first true test reaches the cap: the
// same no-value result and loop-cap status as running the cap's iterations, at one test's cost.
constexpr int32_t kLoopCappedAtOnce = 1;
inline bool loopCappedAtOnce(const Instr& in) {
  return in.op == Op::Loop && in.ib == kLoopCappedAtOnce;
}
// Iterations the loop `in` may run before its next true test reaches its cap `cap`.
inline int loopIterationLimit(const Instr& in, int cap) { return loopCappedAtOnce(in) ? 0 : cap; }

enum class SlotRole : uint8_t { Local, X, S };

struct SlotInfo {
  std::string name;  // "x[1]", "centre[2]", "r", ...: for messages and dumps
  SlotRole role = SlotRole::Local;
};

struct Program {
  std::string file;        // source file name, for diagnostics
  std::string objectName;  // the selected (main) object, lower case
  int xDim = 3, aDim = 1, sDim = 1;
  std::vector<Instr> code;
  std::vector<SlotInfo> slots;
  std::vector<int> attrSlots;  // slot holding s[i+1] at the end of evaluation
  ValueId result = kNoValue;   // top-level value of the body assignment
  int loopCap = kDefaultLoopCap;

  int slotCount() const { return static_cast<int>(slots.size()); }
  bool hasControlFlow() const;  // any If or Loop
};

// Appends instructions; used by the lowering and by the hfLib builders. Folding and
// simplification are left to the passes (passes.h), so builders stay plain.
class Builder {
 public:
  explicit Builder(Program& p) : p_(p) {}

  void setLoc(SourceLoc loc) { loc_ = loc; }
  SourceLoc loc() const { return loc_; }

  ValueId constant(double v);
  ValueId input(int index0);
  ValueId param(int index0);
  ValueId unary(Op op, ValueId a);
  ValueId binary(Op op, ValueId a, ValueId b);
  ValueId select(ValueId cond, ValueId a, ValueId b);
  ValueId zeroSetHint(ValueId value, ValueId polynomial);

  int newSlot(std::string name, SlotRole role = SlotRole::Local);
  int newArray(const std::string& name, int size, SlotRole role = SlotRole::Local);  // first slot
  ValueId load(int slot);
  void store(int slot, ValueId v);
  ValueId loadIndexed(int firstSlot, int size, ValueId index1);
  void storeIndexed(int firstSlot, int size, ValueId index1, ValueId v);

  void beginIf(ValueId cond);
  void beginElse();
  void endIf();
  void beginLoop(int cap);
  void loopTest(ValueId cond);
  void endLoop();

  // Convenience for hfLib formulas.
  ValueId add(ValueId a, ValueId b) { return binary(Op::Add, a, b); }
  ValueId sub(ValueId a, ValueId b) { return binary(Op::Sub, a, b); }
  ValueId mul(ValueId a, ValueId b) { return binary(Op::Mul, a, b); }
  ValueId div(ValueId a, ValueId b) { return binary(Op::Div, a, b); }
  ValueId sq(ValueId a) { return unary(Op::Square, a); }
  ValueId neg(ValueId a) { return unary(Op::Neg, a); }

  Program& program() { return p_; }

 private:
  ValueId emit(Instr in);
  Program& p_;
  SourceLoc loc_;
};

// Text form, one instruction per line: "%12 = add %3, %11   ; 7:14". Used by --dump ir.
std::string printProgram(const Program& p);

// Structural checks (operand ids defined earlier and visible, regions balanced, slots in
// range). Returns an empty string when valid, else a message. For bugs, not user errors.
std::string verifyProgram(const Program& p);

}  // namespace hfc
