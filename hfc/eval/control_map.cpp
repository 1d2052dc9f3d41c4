// Bracket matching for If/Else/EndIf and Loop/LoopTest/EndLoop.
#include "hfc/eval/control_map.h"

namespace hfc {

ControlMap::ControlMap(const Program& p)
    : match(p.code.size(), -1), endIf(p.code.size(), -1), arity(p.code.size(), 0) {
  for (size_t i = 0; i < p.code.size(); ++i) arity[i] = static_cast<unsigned char>(opInfo(p.code[i].op).arity);
  initialInit.resize(p.slots.size());
  for (size_t s = 0; s < p.slots.size(); ++s) initialInit[s] = p.slots[s].role == SlotRole::S ? 1 : 0;
  struct Open {
    int start;            // If or Loop
    int elseAt = -1;      // Else of an If
    std::vector<int> tests;  // LoopTests of a Loop
  };
  std::vector<Open> stack;
  for (int i = 0; i < static_cast<int>(p.code.size()); ++i) {
    switch (p.code[i].op) {
      case Op::If:
      case Op::Loop: {
        Open o;
        o.start = i;
        stack.push_back(std::move(o));
        break;
      }
      case Op::Else:
        if (!stack.empty()) stack.back().elseAt = i;
        break;
      case Op::LoopTest:
        // A LoopTest belongs to the innermost open Loop.
        for (int k = static_cast<int>(stack.size()) - 1; k >= 0; --k)
          if (p.code[stack[k].start].op == Op::Loop) {
            stack[k].tests.push_back(i);
            break;
          }
        break;
      case Op::EndIf:
        if (!stack.empty()) {
          Open o = stack.back();
          stack.pop_back();
          match[o.start] = o.elseAt >= 0 ? o.elseAt : i;
          endIf[o.start] = i;
          if (o.elseAt >= 0) match[o.elseAt] = i;
          match[i] = o.start;
        }
        break;
      case Op::EndLoop:
        if (!stack.empty()) {
          Open o = stack.back();
          stack.pop_back();
          match[o.start] = i;
          match[i] = o.start;
          for (int t : o.tests) match[t] = i;
        }
        break;
      default: break;
    }
  }
}

}  // namespace hfc
