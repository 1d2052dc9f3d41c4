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
    default: return false;
  }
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
      default: break;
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
