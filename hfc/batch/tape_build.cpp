// Lir -> Tape: dead-store and dead-code elimination, slot compaction, linear-scan register
// allocation (a value register is reused as soon as the value's last use has passed, with
// lifetimes stretched over loops that use a value defined outside them), and encoding of
// operand modes and jump targets for the interpreter. buildTape runs these phases in order.
#include <algorithm>
#include <stdexcept>

#include "hfc/batch/tape.h"

namespace hfc::batch {

namespace {

int arityOf(LOp op) {
  switch (op) {
#define HF_OP(name, arity, kind, text) \
  case LOp::name:                      \
    return arity;
#include "hfc/ir/ops.def"
#undef HF_OP
    case LOp::Copy:
    case LOp::PowInt: return 1;
    case LOp::PowReal: return 2;
    case LOp::Bcast:
    case LOp::Count: return 0;  // Bcast's operand is its immediate
  }
  return 0;
}

bool isControl(LOp op) {
  return op == LOp::If || op == LOp::Else || op == LOp::EndIf || op == LOp::Loop ||
         op == LOp::LoopTest || op == LOp::EndLoop;
}
bool isStore(LOp op) { return op == LOp::StoreVar || op == LOp::StoreIdx; }
bool yields(LOp op) { return !isControl(op) && !isStore(op); }

// Operands that are values, in operand order (up to 3).
int valueOperands(const LInstr& in, int32_t out[3]) {
  int n = 0;
  const Opnd* ops[3] = {&in.a, &in.b, &in.c};
  int ar = arityOf(in.op);
  for (int k = 0; k < ar; ++k)
    if (!ops[k]->isImm()) out[n++] = ops[k]->v;
  return n;
}

void eliminateDead(Lir& lir) {
  const int n = static_cast<int>(lir.code.size());
  std::vector<char> keep(lir.slotCount, 0);
  for (const LOutput& o : lir.outputs)
    if (o.slot >= 0) keep[o.slot] = 1;
  for (int round = 0; round < 2; ++round) {
    std::vector<int> lastRead(lir.slotCount, -1);
    std::vector<char> inLoop(n, 0);
    int loops = 0;
    for (int i = 0; i < n; ++i) {
      const LInstr& in = lir.code[i];
      if (in.op == LOp::Loop) ++loops;
      if (in.op == LOp::EndLoop) --loops;
      inLoop[i] = loops > 0;
      if (in.dead) continue;
      if (in.op == LOp::LoadVar) lastRead[in.ia] = i;
      if (in.op == LOp::LoadIdx)
        for (int s = in.ia; s < in.ia + in.ib; ++s) lastRead[s] = i;
    }
    for (int i = 0; i < n; ++i) {
      LInstr& in = lir.code[i];
      if (in.dead || inLoop[i]) continue;
      if (in.op == LOp::StoreVar && !keep[in.ia] && lastRead[in.ia] < i) in.dead = true;
      if (in.op == LOp::StoreIdx) {
        bool read = false;
        for (int s = in.ia; s < in.ia + in.ib; ++s) read |= keep[s] || lastRead[s] > i;
        if (!read) in.dead = true;
      }
    }
    std::vector<char> live(n, 0);
    for (const LOutput& o : lir.outputs)
      if (o.slot < 0 && !o.value.isImm()) live[o.value.v] = 1;
    for (int i = n - 1; i >= 0; --i) {
      LInstr& in = lir.code[i];
      if (in.dead) continue;
      bool root = isControl(in.op) || isStore(in.op);
      if (!root && !live[i]) {
        in.dead = true;
        continue;
      }
      int32_t ops[3];
      int k = valueOperands(in, ops);
      for (int j = 0; j < k; ++j) live[ops[j]] = 1;
    }
  }
}

// Slots actually touched (by live instructions or as outputs).
std::vector<char> usedSlots(const Lir& lir) {
  std::vector<char> used(lir.slotCount, 0);
  for (const LInstr& in : lir.code) {
    if (in.dead) continue;
    if (in.op == LOp::LoadVar || in.op == LOp::StoreVar) used[in.ia] = 1;
    if (in.op == LOp::LoadIdx || in.op == LOp::StoreIdx)
      for (int s = in.ia; s < in.ia + in.ib; ++s) used[s] = 1;
  }
  for (const LOutput& o : lir.outputs)
    if (o.slot >= 0) used[o.slot] = 1;
  return used;
}

// The used slots renumbered in order as the tape's first registers (dynamically indexed
// arrays stay contiguous because all their elements count as touched); -1 for the others.
// Sets t.regCount to their number.
std::vector<int> slotRegisters(const Lir& lir, const std::vector<char>& used, Tape& t) {
  std::vector<int> slotReg(lir.slotCount, -1);
  int m = 0;
  for (int s = 0; s < lir.slotCount; ++s)
    if (used[s]) slotReg[s] = m++;
  t.regCount = m;
  return slotReg;
}

// t.zeroRegs: the slot registers to clear per chunk, every used slot unless its first access
// is an unconditional StoreVar.
void zeroInitialisedSlots(const Lir& lir, const std::vector<char>& used,
                          const std::vector<int>& slotReg, Tape& t) {
  std::vector<char> seen(lir.slotCount, 0);
  int depth = 0;
  for (const LInstr& in : lir.code) {
    if (in.op == LOp::If || in.op == LOp::Loop) ++depth;
    if (in.op == LOp::EndIf || in.op == LOp::EndLoop) --depth;
    if (in.dead) continue;
    if (in.op == LOp::StoreVar && !seen[in.ia]) {
      seen[in.ia] = 1;
      if (depth > 0) t.zeroRegs.push_back(static_cast<uint16_t>(slotReg[in.ia]));
    } else if (in.op == LOp::LoadVar || in.op == LOp::LoadIdx || in.op == LOp::StoreIdx) {
      int lo = in.ia, hi = in.op == LOp::LoadVar ? in.ia + 1 : in.ia + in.ib;
      for (int s = lo; s < hi; ++s)
        if (!seen[s]) {
          seen[s] = 1;
          t.zeroRegs.push_back(static_cast<uint16_t>(slotReg[s]));
        }
    }
  }
  for (int s = 0; s < lir.slotCount; ++s)
    if (used[s] && !seen[s]) t.zeroRegs.push_back(static_cast<uint16_t>(slotReg[s]));
}

// Loop structure: innermost enclosing loop of each instruction, and each loop's span.
struct Loops {
  std::vector<int> of;                  // per instruction: its innermost loop, or -1
  std::vector<int> parent, start, end;  // per loop
};

Loops loopStructure(const Lir& lir) {
  const int n = static_cast<int>(lir.code.size());
  Loops l;
  l.of.assign(n, -1);
  std::vector<int> stack;
  for (int i = 0; i < n; ++i) {
    const LInstr& in = lir.code[i];
    if (in.op == LOp::EndLoop) {
      l.end[stack.back()] = i;
      stack.pop_back();
    }
    l.of[i] = stack.empty() ? -1 : stack.back();
    if (in.op == LOp::Loop) {
      l.parent.push_back(stack.empty() ? -1 : stack.back());
      l.start.push_back(i);
      l.end.push_back(n);
      stack.push_back(static_cast<int>(l.start.size()) - 1);
    }
  }
  return l;
}

// Last use of every value, stretched to the end of the outermost loop that contains the
// use but not the definition; outputs live for ever (kForever).
constexpr int kForever = 1 << 30;

std::vector<int> lastUses(const Lir& lir, const Loops& loops) {
  const int n = static_cast<int>(lir.code.size());
  std::vector<int> lastUse(n, -1);
  for (int i = 0; i < n; ++i) {
    const LInstr& in = lir.code[i];
    if (in.dead) continue;
    int32_t ops[3];
    int k = valueOperands(in, ops);
    for (int j = 0; j < k; ++j) {
      int v = ops[j], end = i;
      for (int L = loops.of[i]; L >= 0; L = loops.parent[L])
        if (loops.start[L] > v) end = std::max(end, loops.end[L]);
      lastUse[v] = std::max(lastUse[v], end);
    }
  }
  for (const LOutput& o : lir.outputs)
    if (o.slot < 0 && !o.value.isImm()) lastUse[o.value.v] = kForever;
  return lastUse;
}

// Linear scan: the register of every value (-1 for instructions without a result). Value
// registers follow the slot registers (firstReg of them); *regCount gets the total.
std::vector<int> allocateRegisters(const Lir& lir, const std::vector<int>& lastUse, int firstReg,
                                   int* regCount) {
  const int n = static_cast<int>(lir.code.size());
  std::vector<int> reg(n, -1);
  std::vector<int> freeRegs;
  std::vector<std::vector<int>> dying(n + 1);
  for (int v = 0; v < n; ++v)
    if (!lir.code[v].dead && yields(lir.code[v].op) && lastUse[v] >= 0 && lastUse[v] < n)
      dying[lastUse[v]].push_back(v);
  int nextReg = firstReg;
  auto fresh = [&]() {
    if (!freeRegs.empty()) {
      int r = freeRegs.back();
      freeRegs.pop_back();
      return r;
    }
    return nextReg++;
  };
  for (int i = 0; i < n; ++i) {
    const LInstr& in = lir.code[i];
    if (in.dead) continue;
    // Registers of operands used for the last time here are free for the result.
    for (int v : dying[i]) freeRegs.push_back(reg[v]);
    if (yields(in.op)) {
      reg[i] = fresh();
      if (lastUse[i] < 0) freeRegs.push_back(reg[i]);  // unused result
    }
  }
  *regCount = nextReg;
  return reg;
}

// One Lir instruction as a tape instruction: registers, immediates and the operand mode of
// its dispatch key (jump targets are filled by linkControl). depth: open If/Loop regions.
TInstr encodeInstr(const LInstr& in, const std::vector<int>& slotReg, const std::vector<int>& reg,
                   int resultReg, int depth) {
  auto R = [&](const Opnd& o) { return static_cast<uint16_t>(reg[o.v]); };
  TInstr ti;
  ti.d = yields(in.op) ? static_cast<uint16_t>(resultReg) : 0;
  int mode = 0;
  switch (in.op) {
    case LOp::Input: ti.i0 = in.ia; break;
    case LOp::Bcast: ti.fa = static_cast<float>(in.a.imm); break;
    case LOp::LoadVar:  // a copy from the slot's register
      ti.a = static_cast<uint16_t>(slotReg[in.ia]);
      ti.key = keyOf(LOp::Copy, 0);
      return ti;
    case LOp::StoreVar:
      ti.d = static_cast<uint16_t>(slotReg[in.ia]);
      if (in.a.isImm()) {
        mode = 1;
        ti.fa = static_cast<float>(in.a.imm);
      } else {
        ti.a = R(in.a);
      }
      if (depth > 0) mode += 2;
      break;
    case LOp::LoadIdx:
      ti.a = R(in.a);
      ti.i0 = slotReg[in.ia];
      ti.i1 = in.ib;
      break;
    case LOp::StoreIdx:
      ti.a = R(in.a);
      if (in.b.isImm()) {
        mode = 1;
        ti.fb = static_cast<float>(in.b.imm);
      } else {
        ti.b = R(in.b);
      }
      ti.i0 = slotReg[in.ia];
      ti.i1 = in.ib;
      break;
    case LOp::If: ti.a = R(in.a); break;
    case LOp::Loop: ti.i1 = in.ia; break;
    case LOp::LoopTest: ti.a = R(in.a); break;
    case LOp::Else:
    case LOp::EndIf:
    case LOp::EndLoop: break;
    case LOp::PowInt:
      ti.a = R(in.a);
      ti.i0 = in.ia;
      ti.i1 = in.ib;
      break;
    case LOp::PowReal:
      ti.a = R(in.a);
      ti.fb = static_cast<float>(in.b.imm);
      break;
    case LOp::Select:
      ti.a = R(in.a);
      if (in.b.isImm()) {
        mode |= 1;
        ti.fa = static_cast<float>(in.b.imm);
      } else {
        ti.b = R(in.b);
      }
      if (in.c.isImm()) {
        mode |= 2;
        ti.fb = static_cast<float>(in.c.imm);
      } else {
        ti.c = R(in.c);
      }
      break;
    case LOp::Neg:
    case LOp::Add:
    case LOp::Sub:
    case LOp::Mul:
    case LOp::Div:
    case LOp::Pow:
    case LOp::Square:
    case LOp::Sqrt:
    case LOp::Exp:
    case LOp::Log:
    case LOp::Log10:
    case LOp::Sin:
    case LOp::Cos:
    case LOp::Tan:
    case LOp::Asin:
    case LOp::Acos:
    case LOp::Atan:
    case LOp::Atan2:
    case LOp::Sinh:
    case LOp::Cosh:
    case LOp::Tanh:
    case LOp::Abs:
    case LOp::Min:
    case LOp::Max:
    case LOp::Floor:
    case LOp::Ceil:
    case LOp::Trunc:
    case LOp::Frac:
    case LOp::Round:
    case LOp::Fmod:
    case LOp::ROr:
    case LOp::RAnd:
    case LOp::RSub:
    case LOp::Lt:
    case LOp::Le:
    case LOp::Gt:
    case LOp::Ge:
    case LOp::EqEps:
    case LOp::NeEps:
    case LOp::And:
    case LOp::Or:
    case LOp::Not:
    case LOp::ZeroSetHint:
    case LOp::Copy: {  // by arity: binary ops take one immediate operand (mode 1 or 2)
      const int ar = arityOf(in.op);
      if (ar == 1) {
        ti.a = R(in.a);
      } else if (ar == 2) {
        if (in.b.isImm()) {
          mode = 1;
          ti.a = R(in.a);
          ti.fb = static_cast<float>(in.b.imm);
        } else if (in.a.isImm()) {
          mode = 2;
          ti.fa = static_cast<float>(in.a.imm);
          ti.b = R(in.b);
        } else {
          ti.a = R(in.a);
          ti.b = R(in.b);
        }
      }
      break;
    }
    case LOp::Const:
    case LOp::Param:
    case LOp::Count: unexpectedLOp(in.op, "buildTape");  // constants and parameters are immediates
  }
  ti.key = static_cast<uint16_t>(keyOf(in.op, mode));
  return ti;
}

// Jump targets of the instruction about to be appended at `here`: an If or Else jumps to
// its Else/EndIf when no lane takes the part, an EndLoop back to its Loop, and each LoopTest
// of a loop past its EndLoop. ctlStack holds the open If/Loop/Else tape indices.
void linkControl(Tape& t, TInstr& ti, LOp op, std::vector<int>& ctlStack, int& depth) {
  const int here = static_cast<int>(t.code.size());
  switch (op) {
    case LOp::If:
    case LOp::Loop:
      ctlStack.push_back(here);
      ++depth;
      t.maxDepth = std::max(t.maxDepth, depth);
      t.hasControl = true;
      break;
    case LOp::Else:
      t.code[ctlStack.back()].i0 = here;  // If jumps here when no lane takes the then-part
      ctlStack.back() = here;
      break;
    case LOp::EndIf:
      t.code[ctlStack.back()].i0 = here;
      ctlStack.pop_back();
      --depth;
      break;
    case LOp::EndLoop: {
      int loop = ctlStack.back();
      ctlStack.pop_back();
      ti.i0 = loop;
      for (int j = loop + 1; j < here; ++j)
        if (static_cast<LOp>(t.code[j].key >> 2) == LOp::LoopTest && t.code[j].i0 == 0)
          t.code[j].i0 = here;
      --depth;
      break;
    }
    case LOp::Const:
    case LOp::Input:
    case LOp::Param:
    case LOp::LoadVar:
    case LOp::StoreVar:
    case LOp::LoadIdx:
    case LOp::StoreIdx:
    case LOp::Neg:
    case LOp::Add:
    case LOp::Sub:
    case LOp::Mul:
    case LOp::Div:
    case LOp::Pow:
    case LOp::Square:
    case LOp::Sqrt:
    case LOp::Exp:
    case LOp::Log:
    case LOp::Log10:
    case LOp::Sin:
    case LOp::Cos:
    case LOp::Tan:
    case LOp::Asin:
    case LOp::Acos:
    case LOp::Atan:
    case LOp::Atan2:
    case LOp::Sinh:
    case LOp::Cosh:
    case LOp::Tanh:
    case LOp::Abs:
    case LOp::Min:
    case LOp::Max:
    case LOp::Floor:
    case LOp::Ceil:
    case LOp::Trunc:
    case LOp::Frac:
    case LOp::Round:
    case LOp::Fmod:
    case LOp::ROr:
    case LOp::RAnd:
    case LOp::RSub:
    case LOp::Lt:
    case LOp::Le:
    case LOp::Gt:
    case LOp::Ge:
    case LOp::EqEps:
    case LOp::NeEps:
    case LOp::And:
    case LOp::Or:
    case LOp::Not:
    case LOp::Select:
    case LOp::ZeroSetHint:
    case LOp::LoopTest:
    case LOp::Copy:
    case LOp::Bcast:
    case LOp::PowInt:
    case LOp::PowReal:
    case LOp::Count: break;  // no jump
  }
}

// The live instructions in order, each encoded and linked, then the End sentinel.
void encode(const Lir& lir, const std::vector<int>& slotReg, const std::vector<int>& reg, Tape& t) {
  std::vector<int> ctlStack;
  int depth = 0;
  for (size_t i = 0; i < lir.code.size(); ++i) {
    const LInstr& in = lir.code[i];
    if (in.dead) continue;
    TInstr ti = encodeInstr(in, slotReg, reg, reg[i], depth);
    linkControl(t, ti, in.op, ctlStack, depth);
    if (!isControl(in.op) && in.op != LOp::Input) ++t.opCount;
    t.code.push_back(ti);
  }
  // Each LoopTest must have found its EndLoop; nested loops' tests were patched first because
  // inner EndLoops come first, and a patched test is never re-patched (i0 != 0).
  t.code.push_back(TInstr{});  // End sentinel: key 0 (Const never reaches a tape)
}

// Where each output is at the end of a chunk: a register (a slot's or a value's) or a
// constant.
void encodeOutputs(const Lir& lir, const std::vector<int>& slotReg, const std::vector<int>& reg,
                   Tape& t) {
  for (const LOutput& o : lir.outputs) {
    TOutput to;
    if (o.slot >= 0) {
      to.reg = slotReg[o.slot];
    } else if (o.value.isImm()) {
      to.imm = static_cast<float>(o.value.imm);
    } else {
      to.reg = reg[o.value.v];
    }
    t.outputs.push_back(to);
  }
}

}  // namespace

Tape buildTape(Lir lir) {
  eliminateDead(lir);
  Tape t;
  const std::vector<char> used = usedSlots(lir);
  const std::vector<int> slotReg = slotRegisters(lir, used, t);
  zeroInitialisedSlots(lir, used, slotReg, t);
  const std::vector<int> lastUse = lastUses(lir, loopStructure(lir));
  int regCount = 0;
  const std::vector<int> reg = allocateRegisters(lir, lastUse, t.regCount, &regCount);
  encode(lir, slotReg, reg, t);
  t.regCount = std::max(regCount, t.regCount);
  if (t.regCount > 65535) throw std::runtime_error("batch evaluator: too many registers");
  encodeOutputs(lir, slotReg, reg, t);
  return t;
}

}  // namespace hfc::batch
