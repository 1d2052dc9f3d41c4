// Common-subexpression elimination over pure ops (leaves included), scoped by region: a value
// may replace an identical later one only while the earlier value's region is still open
// (it is then visible). Commutative ops are keyed with sorted operands.
#include <bit>
#include <cstring>
#include <unordered_map>
#include <vector>

#include "hfc/passes/passes.h"
#include "hfc/passes/rewrite.h"

namespace hfc {

using namespace passes;

namespace {

struct Key {
  Op op;
  ValueId a, b, c;
  int32_t ia;
  uint64_t imm;
  bool operator==(const Key&) const = default;
};

struct KeyHash {
  size_t operator()(const Key& k) const {
    uint64_t h = static_cast<uint64_t>(k.op) * 0x9E3779B97F4A7C15ull;
    auto mix = [&](uint64_t v) { h = (h ^ v) * 0x100000001B3ull + (h >> 29); };
    mix(static_cast<uint32_t>(k.a));
    mix(static_cast<uint32_t>(k.b));
    mix(static_cast<uint32_t>(k.c));
    mix(static_cast<uint32_t>(k.ia));
    mix(k.imm);
    return static_cast<size_t>(h);
  }
};

bool commutative(Op op) {
  switch (op) {
    case Op::Add:
    case Op::Mul:
    case Op::Min:
    case Op::Max:
    case Op::ROr:
    case Op::RAnd:
    case Op::EqEps:
    case Op::NeEps:
    case Op::And:
    case Op::Or: return true;
    case Op::Const:
    case Op::Input:
    case Op::Param:
    case Op::LoadVar:
    case Op::StoreVar:
    case Op::LoadIdx:
    case Op::StoreIdx:
    case Op::Neg:
    case Op::Sub:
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
    case Op::Floor:
    case Op::Ceil:
    case Op::Trunc:
    case Op::Frac:
    case Op::Round:
    case Op::Fmod:
    case Op::RSub:
    case Op::Lt:
    case Op::Le:
    case Op::Gt:
    case Op::Ge:
    case Op::Not:
    case Op::Select:
    case Op::ZeroSetHint:
    case Op::If:
    case Op::Else:
    case Op::EndIf:
    case Op::Loop:
    case Op::LoopTest:
    case Op::EndLoop: return false;
  }
  return false;
}

}  // namespace

bool eliminateCommonSubexpressions(Program& p) {
  const int n = static_cast<int>(p.code.size());
  std::vector<ValueId> repl = identityMap(p);
  std::unordered_map<Key, ValueId, KeyHash> table;
  std::vector<std::vector<Key>> scopes(1);  // keys added per open region
  bool changed = false;
  auto closeScope = [&]() {
    for (const Key& k : scopes.back()) table.erase(k);
    scopes.pop_back();
  };
  for (int i = 0; i < n; ++i) {
    Instr& in = p.code[i];
    for (int k = 0; k < operandCount(in); ++k) {
      ValueId& v = operand(in, k);
      while (repl[v] != v) v = repl[v];
    }
    switch (in.op) {
      case Op::If:
      case Op::Loop: scopes.emplace_back(); continue;
      case Op::Else:
        closeScope();
        scopes.emplace_back();
        continue;
      case Op::EndIf:
      case Op::EndLoop: closeScope(); continue;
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
    if (opInfo(in.op).kind != OpKind::Pure) continue;
    Key key{in.op, in.a, in.b, in.c, in.ia, std::bit_cast<uint64_t>(in.imm)};
    if (commutative(in.op) && key.b < key.a) std::swap(key.a, key.b);
    auto it = table.find(key);
    if (it != table.end()) {
      repl[i] = it->second;
      changed = true;
    } else {
      table.emplace(key, i);
      scopes.back().push_back(key);
    }
  }
  if (!changed) return false;
  std::vector<char> keep(n, 1);
  for (int i = 0; i < n; ++i)
    if (repl[i] != i) keep[i] = 0;
  compact(p, repl, keep);
  return true;
}

}  // namespace hfc
