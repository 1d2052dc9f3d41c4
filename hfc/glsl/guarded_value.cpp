// emitGuardedValue (guarded_value.h). Each live instruction gets an owner: the innermost guard
// operand ("side") that every path from it to the result passes through, or the function body.
// A side's instructions are written in a branch of their own just before their guard, taken
// unless the guard's choice drops that side; what two sides share stays outside both. Memory
// instructions (and what they need) stay in the body, in their order.
#include "hfc/glsl/guarded_value.h"

#include <map>

#include "hfc/glsl/glsl_form.h"

namespace hfc {

namespace {

using glsl::Writer;

int operandCount(const Instr& in) { return in.op == Op::ZeroSetHint ? 1 : opInfo(in.op).arity; }
ValueId operandAt(const Instr& in, int k) { return k == 0 ? in.a : (k == 1 ? in.b : in.c); }
// The operands a guard's choice may leave out: a and b, or a Select's two branches.
bool isSide(const Instr& in, int k) { return in.op == Op::Select ? k >= 1 : k <= 1; }
bool countsAsOp(const Instr& in) {
  const OpInfo& info = opInfo(in.op);
  return info.kind == OpKind::Pure && info.arity > 0 && in.op != Op::ZeroSetHint;
}

// Owners and the tree of sides (node 0 is the body).
struct Owners {
  std::vector<int> owner;                   // per instruction; -1: dead
  std::vector<int> parent, depth;           // per node
  std::map<std::pair<int, int>, int> side;  // (guard instruction, operand slot) -> node
  std::vector<std::vector<int>> members;    // per node, in instruction order
  std::vector<int> guard;                   // per instruction: guard number or -1

  int lca(int x, int y) const {
    while (depth[x] > depth[y]) x = parent[x];
    while (depth[y] > depth[x]) y = parent[y];
    while (x != y) x = parent[x], y = parent[y];
    return x;
  }

  Owners(const Program& p, const std::vector<int>& guards) {
    const int n = static_cast<int>(p.code.size());
    owner.assign(n, -1);
    guard.assign(n, -1);
    for (size_t g = 0; g < guards.size(); ++g)
      if (guards[g] >= 0 && guards[g] < n) guard[guards[g]] = static_cast<int>(g);
    parent.push_back(-1), depth.push_back(0);
    // Slots some load reads: a store to any other slot (an attribute) is not needed for f.
    std::vector<uint8_t> read(p.slotCount(), 0);
    for (const Instr& in : p.code) {
      if (in.op == Op::LoadVar && in.ia >= 0 && in.ia < p.slotCount()) read[in.ia] = 1;
      if (in.op == Op::LoadIdx)
        for (int s = in.ia; s < in.ia + in.ib && s < p.slotCount(); ++s) read[s] = 1;
    }
    for (int i = n - 1; i >= 0; --i) {
      const Instr& in = p.code[i];
      // Memory instructions stay, except stores nothing loads; control instructions are live
      // only as their operands' users (guardedValueApplies rejects a live one).
      const bool pinned = opInfo(in.op).kind == OpKind::Memory &&
                          !(in.op == Op::StoreVar && (in.ia < 0 || !read[in.ia]));
      if (pinned || i == p.result) owner[i] = 0;
      if (owner[i] < 0) continue;
      const int ar = operandCount(in);
      for (int k = 0; k < ar; ++k) {
        const ValueId j = operandAt(in, k);
        if (j < 0 || j >= n) continue;
        int ctx = owner[i];
        bool shared = false;  // the same value on both sides: never left out
        for (int k2 = 0; k2 < ar; ++k2)
          shared |= k2 != k && operandAt(in, k2) == j && isSide(in, k2);
        if (guard[i] >= 0 && isSide(in, k) && !shared) {
          auto [it, added] = side.emplace(std::make_pair(i, k), static_cast<int>(parent.size()));
          if (added) parent.push_back(owner[i]), depth.push_back(depth[owner[i]] + 1);
          ctx = it->second;
        }
        owner[j] = owner[j] < 0 ? ctx : lca(owner[j], ctx);
      }
    }
    members.resize(parent.size());
    for (int i = 0; i < n; ++i)
      if (owner[i] >= 0) members[owner[i]].push_back(i);
  }
};

class Emitter {
 public:
  Emitter(const Program& p, const std::vector<int>& guards, Writer& out)
      : p_(p),
        own_(p, guards),
        layout_(p),
        walk_{p, out, layout_, glsl::valueForm(), 0, std::vector<std::vector<int>>(p.code.size())},
        out_(out),
        predeclared_(p.code.size(), 0) {}

  void body() {
    for (int s = 0; s < p_.slotCount(); ++s)
      if (layout_.group[s] < 0) out_.line("float " + layout_.ref(s) + " = " + init(s) + ";");
    for (size_t g = 0; g < layout_.groupFirst.size(); ++g) {
      const std::string n = std::to_string(layout_.groupSize[g]);
      std::string list;
      for (int k = 0; k < layout_.groupSize[g]; ++k)
        list += (k ? ", " : "") + init(layout_.groupFirst[g] + k);
      out_.line("float m" + std::to_string(g) + "[" + n + "] = float[" + n + "](" + list + ");");
    }
    block(0);
    out_.setSourceLine(0);
    out_.line("return " + glsl::named("v", p_.result) + ";");
  }

 private:
  std::string init(int s) const {
    const int xi = layout_.xIndex[s];
    return xi >= 0 ? glsl::valueForm().input(xi) : "0.0";
  }
  std::string val(ValueId v) const { return glsl::named("v", v); }

  void block(int node) {
    for (int i : own_.members[node]) {
      if (own_.guard[i] >= 0)
        guarded(i);
      else
        plain(i);
    }
  }

  void def(int i, const std::string& expr) {
    out_.line((predeclared_[i] ? "" : "float ") + val(i) + " = " + expr + ";");
  }

  void plain(int i) {
    const Instr& in = p_.code[i];
    const glsl::Form& f = glsl::valueForm();
    out_.setSourceLine(in.loc.line);
    switch (opInfo(in.op).kind) {
      case OpKind::Memory:
        if (in.op == Op::LoadVar) def(i, layout_.ref(in.ia));
        if (in.op == Op::StoreVar) out_.line(layout_.ref(in.ia) + " = " + val(in.a) + ";");
        if (in.op == Op::LoadIdx) f.loadIdx(walk_, i);
        if (in.op == Op::StoreIdx) f.storeIdx(walk_, i);
        return;
      case OpKind::Control: return;  // no regions here (guardedValueApplies)
      case OpKind::Pure: break;
    }
    if (in.op == Op::Const) return def(i, f.constant(in.imm));
    if (in.op == Op::Input) return def(i, f.input(in.ia));
    if (in.op == Op::Param) return def(i, f.param(in.ia, p_.aDim));
    auto opnd = [&](ValueId v) { return v == kNoValue ? std::string() : val(v); };
    def(i, f.pure(in.op, opnd(in.a), opnd(in.b), opnd(in.c)));
  }

  void guarded(int i) {
    const Instr& in = p_.code[i];
    const int g = own_.guard[i];
    const std::string c = glsl::named("c", i);
    out_.setSourceLine(in.loc.line);
    out_.line("uint " + c + " = (m[" + std::to_string(g / 16) + "] >> " +
              std::to_string(2 * (g % 16)) + "u) & 3u;");
    const bool select = in.op == Op::Select;
    for (int k = select ? 1 : 0; k < (select ? 3 : 2); ++k) {
      auto it = own_.side.find({i, k});
      if (it == own_.side.end() || own_.members[it->second].empty()) continue;
      const ValueId j = operandAt(in, k);
      if (own_.owner[j] == it->second) {
        out_.line("float " + val(j) + " = 0.0;");
        predeclared_[j] = 1;
      }
      // the side is needed unless the other one survives
      const char* other = select ? (k == 1 ? "3u" : "2u") : (k == 0 ? "2u" : "1u");
      out_.line("if (" + c + " != " + other + ") {");
      out_.indent();
      block(it->second);
      out_.dedent();
      out_.line("}");
    }
    out_.setSourceLine(in.loc.line);
    const std::string whole =
        glsl::valueForm().pure(in.op, val(in.a), val(in.b), select ? val(in.c) : std::string());
    if (select)
      def(i,
          c + " == 2u ? " + val(in.b) + " : (" + c + " == 3u ? " + val(in.c) + " : " + whole + ")");
    else
      def(i,
          c + " == 1u ? " + val(in.a) + " : (" + c + " == 2u ? " + val(in.b) + " : " + whole + ")");
  }

  const Program& p_;
  Owners own_;
  glsl::SlotLayout layout_;
  glsl::Walk walk_;
  Writer& out_;
  std::vector<uint8_t> predeclared_;
};

}  // namespace

bool guardedValueApplies(const Program& p) {
  if (p.result < 0) return false;
  // Regions may only compute what f does not need (the attributes' branches).
  const Owners own(p, {});
  int depth = 0;
  for (size_t i = 0; i < p.code.size(); ++i) {
    const Op op = p.code[i].op;
    if (op == Op::EndIf || op == Op::EndLoop) --depth;
    if ((depth > 0 || opInfo(op).kind == OpKind::Control) && own.owner[i] >= 0) return false;
    if (op == Op::If || op == Op::Loop) ++depth;
  }
  return true;
}

std::string emitGuardedValue(const Program& p, const std::vector<int>& guards) {
  Writer w;
  w.line("float hf_value_guarded(vec3 p, uvec3 m) {");
  w.indent();
  Emitter(p, guards, w).body();
  w.dedent();
  w.setSourceLine(0);
  w.line("}");
  return w.code();
}

GuardedOps guardedOps(const Program& p, const std::vector<int>& guards) {
  const Owners own(p, guards);
  GuardedOps r;
  for (size_t i = 0; i < p.code.size(); ++i) {
    if (own.owner[i] < 0 || !countsAsOp(p.code[i])) continue;
    ++r.total;
    r.unguarded += own.owner[i] == 0;
  }
  return r;
}

}  // namespace hfc
