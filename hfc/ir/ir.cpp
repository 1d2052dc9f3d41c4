// IR core: the op table, the builder, the printer and the structural verifier.
#include "hfc/ir/ir.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace hfc {

namespace {
const OpInfo kOpInfo[] = {
#define HF_OP(name, arity, kind, text) {text, arity, OpKind::kind},
#include "hfc/ir/ops.def"
#undef HF_OP
};
}  // namespace

const OpInfo& opInfo(Op op) { return kOpInfo[static_cast<int>(op)]; }
int opCount() { return static_cast<int>(sizeof(kOpInfo) / sizeof(kOpInfo[0])); }

bool hasResult(Op op) {
  if (op == Op::StoreVar || op == Op::StoreIdx) return false;
  return opInfo(op).kind != OpKind::Control;
}

void unexpectedOp(Op op, const char* where) {
  throw std::logic_error(std::string(where) + ": unexpected op '" + opInfo(op).name + "'");
}

bool Program::hasControlFlow() const {
  for (const Instr& in : code)
    if (in.op == Op::If || in.op == Op::Loop) return true;
  return false;
}

ValueId Builder::emit(Instr in) {
  in.loc = loc_;
  p_.code.push_back(in);
  return static_cast<ValueId>(p_.code.size() - 1);
}

ValueId Builder::constant(double v) {
  Instr in;
  in.op = Op::Const;
  in.imm = v;
  return emit(in);
}
ValueId Builder::input(int index0) {
  Instr in;
  in.op = Op::Input;
  in.ia = index0;
  return emit(in);
}
ValueId Builder::param(int index0) {
  Instr in;
  in.op = Op::Param;
  in.ia = index0;
  return emit(in);
}
ValueId Builder::unary(Op op, ValueId a) {
  Instr in;
  in.op = op;
  in.a = a;
  return emit(in);
}
ValueId Builder::binary(Op op, ValueId a, ValueId b) {
  Instr in;
  in.op = op;
  in.a = a;
  in.b = b;
  return emit(in);
}
ValueId Builder::select(ValueId cond, ValueId a, ValueId b) {
  Instr in;
  in.op = Op::Select;
  in.a = cond;
  in.b = a;
  in.c = b;
  return emit(in);
}
ValueId Builder::zeroSetHint(ValueId value, ValueId polynomial) {
  return binary(Op::ZeroSetHint, value, polynomial);
}

int Builder::newSlot(std::string name, SlotRole role) {
  p_.slots.push_back({std::move(name), role});
  return p_.slotCount() - 1;
}
int Builder::newArray(const std::string& name, int size, SlotRole role) {
  int first = p_.slotCount();
  for (int i = 0; i < size; ++i) newSlot(name + "[" + std::to_string(i + 1) + "]", role);
  return first;
}
ValueId Builder::load(int slot) {
  Instr in;
  in.op = Op::LoadVar;
  in.ia = slot;
  return emit(in);
}
void Builder::store(int slot, ValueId v) {
  Instr in;
  in.op = Op::StoreVar;
  in.ia = slot;
  in.a = v;
  emit(in);
}
ValueId Builder::loadIndexed(int firstSlot, int size, ValueId index1) {
  Instr in;
  in.op = Op::LoadIdx;
  in.ia = firstSlot;
  in.ib = size;
  in.a = index1;
  return emit(in);
}
void Builder::storeIndexed(int firstSlot, int size, ValueId index1, ValueId v) {
  Instr in;
  in.op = Op::StoreIdx;
  in.ia = firstSlot;
  in.ib = size;
  in.a = index1;
  in.b = v;
  emit(in);
}
void Builder::beginIf(ValueId cond) { unary(Op::If, cond); }
void Builder::beginElse() {
  Instr in;
  in.op = Op::Else;
  emit(in);
}
void Builder::endIf() {
  Instr in;
  in.op = Op::EndIf;
  emit(in);
}
void Builder::beginLoop(int cap) {
  Instr in;
  in.op = Op::Loop;
  in.ia = cap;
  emit(in);
}
void Builder::loopTest(ValueId cond) { unary(Op::LoopTest, cond); }
void Builder::endLoop() {
  Instr in;
  in.op = Op::EndLoop;
  emit(in);
}

std::string printProgram(const Program& p) {
  std::ostringstream os;
  os << "; object " << p.objectName << " x[" << p.xDim << "] a[" << p.aDim << "] s[" << p.sDim
     << "]  " << p.code.size() << " instructions, " << p.slots.size() << " slots\n";
  int depth = 0;
  char buf[64];
  for (size_t i = 0; i < p.code.size(); ++i) {
    const Instr& in = p.code[i];
    if (in.op == Op::Else || in.op == Op::EndIf || in.op == Op::EndLoop) --depth;
    os << std::string(2 * (depth > 0 ? depth : 0), ' ');
    if (hasResult(in.op)) os << "%" << i << " = ";
    os << opInfo(in.op).name;
    switch (in.op) {
      case Op::Const:
        std::snprintf(buf, sizeof buf, " %.17g", in.imm);
        os << buf;
        break;
      case Op::Input: os << " x[" << in.ia + 1 << "]"; break;
      case Op::Param: os << " a[" << in.ia + 1 << "]"; break;
      case Op::LoadVar:
      case Op::StoreVar: os << " $" << in.ia << "(" << p.slots[in.ia].name << ")"; break;
      case Op::LoadIdx:
      case Op::StoreIdx: os << " $" << in.ia << "[" << in.ib << "]"; break;
      case Op::Loop:
        os << " cap=" << in.ia;
        if (loopCappedAtOnce(in)) os << " capped-at-once";
        break;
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
      case Op::ZeroSetHint:
      case Op::If:
      case Op::Else:
      case Op::EndIf:
      case Op::LoopTest:
      case Op::EndLoop: break;  // no immediates
    }
    const ValueId ops[3] = {in.a, in.b, in.c};
    bool first = in.op != Op::StoreVar && in.op != Op::LoadIdx && in.op != Op::StoreIdx &&
                 in.op != Op::LoadVar;
    for (int k = 0; k < opInfo(in.op).arity; ++k) {
      os << (first ? " " : ", ") << "%" << ops[k];
      first = false;
    }
    if (in.loc.line) os << "   ; " << in.loc.line << ":" << in.loc.col;
    os << "\n";
    if (in.op == Op::If || in.op == Op::Else || in.op == Op::Loop) ++depth;
  }
  os << "result %" << p.result;
  for (size_t i = 0; i < p.attrSlots.size(); ++i) os << "  s[" << i + 1 << "]=$" << p.attrSlots[i];
  os << "\n";
  return os.str();
}

std::string verifyProgram(const Program& p) {
  // visibleFrom[v] = region depth marker: a value is visible while its region is open.
  std::vector<int> regionOf(p.code.size(), -1);
  std::vector<int> open;  // stack of region ids
  std::vector<bool> closed;
  int nextRegion = 0;
  open.push_back(nextRegion++);
  closed.push_back(false);
  auto err = [](size_t i, const std::string& m) { return "instr " + std::to_string(i) + ": " + m; };
  for (size_t i = 0; i < p.code.size(); ++i) {
    const Instr& in = p.code[i];
    const ValueId ops[3] = {in.a, in.b, in.c};
    for (int k = 0; k < opInfo(in.op).arity; ++k) {
      ValueId v = ops[k];
      if (v < 0 || static_cast<size_t>(v) >= i) return err(i, "operand not defined before use");
      if (!hasResult(p.code[v].op)) return err(i, "operand has no result");
      if (closed[regionOf[v]]) return err(i, "operand from a closed region");
    }
    if (in.op == Op::LoadVar || in.op == Op::StoreVar) {
      if (in.ia < 0 || in.ia >= p.slotCount()) return err(i, "slot out of range");
    }
    if (in.op == Op::LoadIdx || in.op == Op::StoreIdx) {
      if (in.ia < 0 || in.ib < 1 || in.ia + in.ib > p.slotCount())
        return err(i, "array out of range");
    }
    switch (in.op) {
      case Op::If:
      case Op::Loop:
        regionOf[i] = open.back();
        open.push_back(nextRegion++);
        closed.push_back(false);
        continue;
      case Op::Else:
        if (open.size() < 2) return err(i, "else without if");
        closed[open.back()] = true;
        open.back() = nextRegion++;
        closed.push_back(false);
        continue;
      case Op::EndIf:
      case Op::EndLoop:
        if (open.size() < 2) return err(i, "unbalanced region end");
        closed[open.back()] = true;
        open.pop_back();
        continue;
      case Op::Const:
      case Op::Input:
      case Op::Param:
      case Op::LoadVar:
      case Op::StoreVar:
      case Op::LoadIdx:
      case Op::StoreIdx:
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
      case Op::ZeroSetHint:
      case Op::LoopTest: break;
    }
    regionOf[i] = open.back();
  }
  if (open.size() != 1) return "unclosed region at end of program";
  if (p.result < 0 || static_cast<size_t>(p.result) >= p.code.size() ||
      !hasResult(p.code[p.result].op))
    return "result is not a value";
  if (closed[regionOf[p.result]]) return "result is not top-level";
  for (int s : p.attrSlots)
    if (s < 0 || s >= p.slotCount()) return "attribute slot out of range";
  return {};
}

}  // namespace hfc
