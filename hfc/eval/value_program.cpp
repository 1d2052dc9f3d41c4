// valueProgram (value_program.h): one backward sweep over the tape marking the instructions
// whose every use is an attribute store or another such instruction.
#include "hfc/eval/value_program.h"

#include <algorithm>
#include <vector>

namespace hfc {

namespace {

bool touchesSlots(const Instr& in, const std::vector<char>& attr) {
  const int n = in.op == Op::LoadVar || in.op == Op::StoreVar ? 1 : in.ib;
  for (int k = 0; k < n; ++k) {
    const int s = in.ia + k;
    if (s >= 0 && s < static_cast<int>(attr.size()) && attr[s]) return true;
  }
  return false;
}

}  // namespace

Program valueProgram(const Program& p) {
  const int n = static_cast<int>(p.code.size());
  std::vector<char> attr(static_cast<size_t>(std::max(p.slotCount(), 0)), 0);
  for (int s : p.attrSlots)
    if (s >= 0 && s < static_cast<int>(attr.size())) attr[s] = 1;
  for (const Instr& in : p.code)
    if ((in.op == Op::LoadVar || in.op == Op::LoadIdx) && touchesSlots(in, attr)) return p;
  // attrOnly[i]: i feeds only attribute stores. usedOther[i]: some use of i is not such.
  std::vector<char> attrOnly(n, 0), used(n, 0), usedOther(n, 0);
  if (p.result >= 0 && p.result < n) used[p.result] = usedOther[p.result] = 1;
  for (int i = n - 1; i >= 0; --i) {
    const Instr& in = p.code[i];
    if (in.op == Op::StoreVar || in.op == Op::StoreIdx)
      attrOnly[i] = touchesSlots(in, attr);
    else
      attrOnly[i] = used[i] && !usedOther[i];
    int arity = opInfo(in.op).arity;
    for (ValueId v : {in.a, in.b, in.c}) {
      if (arity-- <= 0) break;
      if (v < 0 || v >= n) continue;
      used[v] = 1;
      // What an attribute-only instruction reads (the stored value, the index of a store by
      // index) is attribute-only unless something else reads it too.
      if (!attrOnly[i]) usedOther[v] = 1;
    }
  }
  Program q = p;
  for (int i = 0; i < n; ++i) {
    if (!attrOnly[i] || q.code[i].op == Op::StoreVar) continue;
    Instr& in = q.code[i];
    const SourceLoc loc = in.loc;
    in = Instr{};
    in.op = Op::Const;
    in.imm = 0.0;
    in.loc = loc;
  }
  return q;
}

}  // namespace hfc
