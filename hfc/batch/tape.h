// The batch evaluator's two internal forms.
//
// * Lir: a linear list like the IR, but with uniform operands (constants, parameters and
//   anything computed from them alone) folded into immediates, slot loads forwarded within a
//   basic block, and the gradient expanded into ordinary ops (see lir_lower.cpp).
// * Tape: the Lir after dead-store/dead-code elimination and register allocation (value
//   registers are reused once their last use has passed), encoded compactly for the SIMD
//   interpreter (run_kernels.h). One register holds kChunk floats (one per lane).
#pragma once

#include <cstdint>
#include <vector>

#include "hfc/ir/ir.h"

namespace hfc::batch {

// Lir/tape ops: the IR ops (same numbering), then private ones.
enum class LOp : uint8_t {
#define HF_OP(name, arity, kind, text) name,
#include "hfc/ir/ops.def"
#undef HF_OP
  Copy,     // d = a
  Bcast,    // d = imm (a register filled with one value)
  PowInt,   // d = a ^ n by repeated multiplication, n = ia >= 0, reciprocal when ib != 0
  PowReal,  // d = a ^ b with b an immediate, not integral: NaN for a < 0
  Count
};

inline LOp lopOf(Op op) { return static_cast<LOp>(op); }

// unexpectedOp (ir.h) for Lir ops: a bug, thrown as std::logic_error naming the op.
[[noreturn]] void unexpectedLOp(LOp op, const char* where);

// An operand: a Lir value (v >= 0) or an immediate.
struct Opnd {
  int32_t v = -1;
  double imm = 0.0;
  bool isImm() const { return v < 0; }
  static Opnd constant(double x) { return Opnd{-1, x}; }
  static Opnd value(int32_t id) { return Opnd{id, 0.0}; }
};

struct LInstr {
  LOp op = LOp::Copy;
  Opnd a, b, c;
  int32_t ia = 0, ib = 0;  // slot / first slot, array size, input coordinate, loop cap, ...
  bool dead = false;
};

// What a tape returns at the end of every chunk: a value or a slot's final contents.
struct LOutput {
  Opnd value;  // used when slot < 0
  int slot = -1;
};

struct Lir {
  std::vector<LInstr> code;
  std::vector<LOutput> outputs;
  int slotCount = 0;
};

// ---- the encoded tape

// Operand modes of the interpreter's dispatch key: key = op * 4 + mode.
//   binary ops: 0 = reg,reg  1 = reg,imm(fb)  2 = imm(fa),reg
//   Select:     bit0 = b is imm (fa), bit1 = c is imm (fb); the condition is a register
//   StoreVar:   1 = store the immediate fa
constexpr int keyOf(LOp op, int mode) { return static_cast<int>(op) * 4 + mode; }

struct TInstr {
  uint16_t key = 0;
  uint16_t d = 0, a = 0, b = 0, c = 0;
  float fa = 0.f, fb = 0.f;
  int32_t i0 = 0, i1 = 0;  // jump target, loop cap, first slot register, array size, coord
};

struct TOutput {
  int reg = -1;  // register holding the output, or -1 for the constant imm
  float imm = 0.f;
};

struct Tape {
  std::vector<TInstr> code;  // ends with a sentinel whose key is 0
  std::vector<TOutput> outputs;
  std::vector<uint16_t> zeroRegs;  // slot registers cleared at the start of every chunk
  int regCount = 0;
  int maxDepth = 0;  // deepest If/Loop nesting
  int opCount = 0;   // arithmetic instructions (for lane-op figures)
  bool hasControl = false;
  int valueOutputs = 1;  // the first outputs a loop cap makes NaN (value, gradient; not s[])
  // Interpreter handler address of every instruction, per chunk-size instantiation (filled
  // by the interpreter on first use; a tape belongs to one evaluator, hence one thread).
  mutable std::vector<const void*> handlers[8];
};

// Program -> Lir. Mode Value: outputs = {result}; Attrs: {result, s[1..K]};
// Grad: {value, d/dx, d/dy, d/dz}.
enum class LirMode { Value, Attrs, Grad };
Lir lowerToLir(const Program& p, const std::vector<double>& params, LirMode mode);

// Lir -> Tape (dead-store and dead-code elimination, register allocation, encoding).
Tape buildTape(Lir lir);

// Scalar value of a pure op on immediates (double, silent domain errors).
double foldOp(LOp op, double a, double b, double c);

}  // namespace hfc::batch
