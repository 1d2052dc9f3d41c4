// Lir -> Tape: dead-store and dead-code elimination, slot compaction, linear-scan register
// allocation (a value register is reused as soon as the value's last use has passed, with
// lifetimes stretched over loops that use a value defined outside them), and encoding of
// operand modes and jump targets for the interpreter.
#include <algorithm>
#include <stdexcept>

#include "hfc/batch/tape.h"

namespace hfc::batch {

namespace {

int arityOf(LOp op) {
  if (op < LOp::Copy) return opInfo(static_cast<Op>(op)).arity;
  switch (op) {
    case LOp::Copy: case LOp::PowInt: case LOp::PowReal: return op == LOp::PowReal ? 2 : 1;
    default: return 0;
  }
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

}  // namespace

Tape buildTape(Lir lir) {
  eliminateDead(lir);
  const int n = static_cast<int>(lir.code.size());
  Tape t;

  // Slots actually touched, renumbered in order (dynamically indexed arrays stay contiguous
  // because all their elements count as touched).
  std::vector<int> slotReg(lir.slotCount, -1);
  {
    std::vector<char> used(lir.slotCount, 0);
    for (const LInstr& in : lir.code) {
      if (in.dead) continue;
      if (in.op == LOp::LoadVar || in.op == LOp::StoreVar) used[in.ia] = 1;
      if (in.op == LOp::LoadIdx || in.op == LOp::StoreIdx)
        for (int s = in.ia; s < in.ia + in.ib; ++s) used[s] = 1;
    }
    for (const LOutput& o : lir.outputs)
      if (o.slot >= 0) used[o.slot] = 1;
    int m = 0;
    for (int s = 0; s < lir.slotCount; ++s)
      if (used[s]) slotReg[s] = m++;
    t.regCount = m;
    // Zero-initialise a slot unless its first access is an unconditional StoreVar.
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
  std::vector<int> loopOf(n, -1), loopParent, loopStart, loopEnd;
  {
    std::vector<int> stack;
    for (int i = 0; i < n; ++i) {
      const LInstr& in = lir.code[i];
      if (in.op == LOp::EndLoop) {
        loopEnd[stack.back()] = i;
        stack.pop_back();
      }
      loopOf[i] = stack.empty() ? -1 : stack.back();
      if (in.op == LOp::Loop) {
        loopParent.push_back(stack.empty() ? -1 : stack.back());
        loopStart.push_back(i);
        loopEnd.push_back(n);
        stack.push_back(static_cast<int>(loopStart.size()) - 1);
      }
    }
  }

  // Last use of every value, stretched to the end of the outermost loop that contains the
  // use but not the definition.
  constexpr int kForever = 1 << 30;
  std::vector<int> lastUse(n, -1);
  for (int i = 0; i < n; ++i) {
    const LInstr& in = lir.code[i];
    if (in.dead) continue;
    int32_t ops[3];
    int k = valueOperands(in, ops);
    for (int j = 0; j < k; ++j) {
      int v = ops[j], end = i;
      for (int L = loopOf[i]; L >= 0; L = loopParent[L])
        if (loopStart[L] > v) end = std::max(end, loopEnd[L]);
      lastUse[v] = std::max(lastUse[v], end);
    }
  }
  for (const LOutput& o : lir.outputs)
    if (o.slot < 0 && !o.value.isImm()) lastUse[o.value.v] = kForever;

  // Linear scan.
  std::vector<int> reg(n, -1);
  std::vector<int> freeRegs;
  std::vector<std::vector<int>> dying(n + 1);
  for (int v = 0; v < n; ++v)
    if (!lir.code[v].dead && yields(lir.code[v].op) && lastUse[v] >= 0 && lastUse[v] < n)
      dying[lastUse[v]].push_back(v);
  int nextReg = t.regCount;
  auto fresh = [&]() {
    if (!freeRegs.empty()) {
      int r = freeRegs.back();
      freeRegs.pop_back();
      return r;
    }
    return nextReg++;
  };

  std::vector<int> tapeIndex(n, -1), ctlStack;
  int depth = 0;
  auto R = [&](const Opnd& o) { return static_cast<uint16_t>(reg[o.v]); };
  for (int i = 0; i < n; ++i) {
    const LInstr& in = lir.code[i];
    if (in.dead) continue;
    // Registers of operands used for the last time here are free for the result.
    for (int v : dying[i]) freeRegs.push_back(reg[v]);
    if (yields(in.op)) {
      reg[i] = fresh();
      if (lastUse[i] < 0) freeRegs.push_back(reg[i]);  // unused result
    }
    TInstr ti;
    ti.d = yields(in.op) ? static_cast<uint16_t>(reg[i]) : 0;
    int mode = 0;
    const int ar = arityOf(in.op);
    switch (in.op) {
      case LOp::Input: ti.i0 = in.ia; break;
      case LOp::Bcast: ti.fa = static_cast<float>(in.a.imm); break;
      case LOp::LoadVar:
        ti.a = static_cast<uint16_t>(slotReg[in.ia]);
        ti.key = keyOf(LOp::Copy, 0);
        break;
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
      case LOp::Else: case LOp::EndIf: case LOp::EndLoop: break;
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
        if (in.b.isImm()) { mode |= 1; ti.fa = static_cast<float>(in.b.imm); } else { ti.b = R(in.b); }
        if (in.c.isImm()) { mode |= 2; ti.fb = static_cast<float>(in.c.imm); } else { ti.c = R(in.c); }
        break;
      default:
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
    if (in.op != LOp::LoadVar) ti.key = static_cast<uint16_t>(keyOf(in.op, mode));
    const int here = static_cast<int>(t.code.size());
    tapeIndex[i] = here;
    switch (in.op) {
      case LOp::If: case LOp::Loop:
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
      default: break;
    }
    if (!isControl(in.op) && in.op != LOp::Input) ++t.opCount;
    t.code.push_back(ti);
  }
  // Each LoopTest must have found its EndLoop; nested loops' tests were patched first because
  // inner EndLoops come first, and a patched test is never re-patched (i0 != 0).
  t.code.push_back(TInstr{});  // End sentinel: key 0 (Const never reaches a tape)
  t.regCount = std::max(nextReg, t.regCount);
  if (t.regCount > 65535) throw std::runtime_error("batch evaluator: too many registers");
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
  return t;
}

}  // namespace hfc::batch
