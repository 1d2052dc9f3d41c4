// The walker: slot layout, declarations, and the instruction walk over structured regions;
// plus the point semantics of indexed memory and control flow shared by the value and
// gradient forms.
#include <algorithm>
#include <map>

#include "hfc/glsl/glsl_form.h"

namespace hfc::glsl {

SlotLayout::SlotLayout(const Program& p)
    : group(p.slotCount(), -1), offset(p.slotCount(), 0), xIndex(p.slotCount(), -1) {
  // Merge the ranges [ia, ia+ib) of indexed accesses into disjoint groups.
  std::vector<std::pair<int, int>> ranges;
  for (const Instr& in : p.code)
    if (in.op == Op::LoadIdx || in.op == Op::StoreIdx) ranges.push_back({in.ia, in.ia + in.ib});
  std::sort(ranges.begin(), ranges.end());
  for (const auto& [b, e] : ranges) {
    if (!groupFirst.empty() && b < groupFirst.back() + groupSize.back()) {
      groupSize.back() = std::max(groupSize.back(), e - groupFirst.back());
    } else {
      groupFirst.push_back(b);
      groupSize.push_back(e - b);
    }
  }
  for (size_t g = 0; g < groupFirst.size(); ++g)
    for (int k = 0; k < groupSize[g]; ++k) {
      group[groupFirst[g] + k] = static_cast<int>(g);
      offset[groupFirst[g] + k] = k;
    }
  int nx = 0;
  for (int s = 0; s < p.slotCount(); ++s)
    if (p.slots[s].role == SlotRole::X) xIndex[s] = nx++;
}

std::string SlotLayout::ref(int slot) const {
  if (group[slot] < 0) return named("r", slot);
  return named("m", group[slot]) + "[" + std::to_string(offset[slot]) + "]";
}

int Walk::capOf(int loopId) const {
  // A loop capped at once reaches its cap at its first true test (kLoopCappedAtOnce).
  if (loopCappedAtOnce(p.code[loopId])) return 0;
  if (loopCap > 0) return loopCap;
  int cap = p.code[loopId].ia;
  return cap > 0 ? cap : kDefaultLoopCap;
}

namespace {

std::string slotInit(const Walk& w, int s) {
  int xi = w.layout.xIndex[s];
  return xi >= 0 ? w.form.input(xi) : w.form.zero();
}

void declareSlots(Walk& w) {
  const std::string t = w.form.type();
  for (int s = 0; s < w.p.slotCount(); ++s)
    if (w.layout.group[s] < 0) w.out.line(t + " " + w.slot(s) + " = " + slotInit(w, s) + ";");
  for (size_t g = 0; g < w.layout.groupFirst.size(); ++g) {
    std::string n = std::to_string(w.layout.groupSize[g]);
    std::string init;
    for (int k = 0; k < w.layout.groupSize[g]; ++k)
      init += (k ? ", " : "") + slotInit(w, w.layout.groupFirst[g] + k);
    w.out.line(t + " m" + std::to_string(g) + "[" + n + "] = " + t + "[" + n + "](" + init + ");");
  }
}

// For every If and Loop: the slots stored anywhere inside its region.
std::vector<std::vector<int>> writtenSlots(const Program& p) {
  std::vector<std::vector<int>> written(p.code.size());
  std::vector<int> open;
  auto add = [&](int s) {
    for (int r : open)
      if (std::find(written[r].begin(), written[r].end(), s) == written[r].end())
        written[r].push_back(s);
  };
  for (size_t i = 0; i < p.code.size(); ++i) {
    const Instr& in = p.code[i];
    switch (in.op) {
      case Op::If:
      case Op::Loop: open.push_back(static_cast<int>(i)); break;
      case Op::EndIf:
      case Op::EndLoop: open.pop_back(); break;
      case Op::StoreVar: add(in.ia); break;
      case Op::StoreIdx:
        for (int k = 0; k < in.ib; ++k) add(in.ia + k);
        break;
      case Op::Const:
      case Op::Input:
      case Op::Param:
      case Op::LoadVar:
      case Op::LoadIdx:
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
      case Op::Else:
      case Op::LoopTest: break;  // stores nothing, opens or closes no region
    }
  }
  for (auto& w : written) std::sort(w.begin(), w.end());
  return written;
}

}  // namespace

void walkBody(const Program& p, const Form& form, const SlotLayout& layout, int loopCap,
              Writer& out) {
  Walk w{p, out, layout, form, loopCap, writtenSlots(p)};
  out.setSourceLine(0);
  declareSlots(w);
  struct Open {
    int id;
    bool hadElse;
  };
  std::vector<Open> regions;
  std::vector<int> loops;
  const std::string t = form.type();
  for (int i = 0; i < static_cast<int>(p.code.size()); ++i) {
    const Instr& in = p.code[i];
    out.setSourceLine(in.loc.line);
    auto def = [&](const std::string& expr) { out.line(t + " " + w.val(i) + " = " + expr + ";"); };
    switch (in.op) {
      case Op::Const: def(form.constant(in.imm)); break;
      case Op::Input: def(form.input(in.ia)); break;
      case Op::Param: def(form.param(in.ia, p.aDim)); break;
      case Op::LoadVar: def(w.slot(in.ia)); break;
      case Op::StoreVar: out.line(w.slot(in.ia) + " = " + w.val(in.a) + ";"); break;
      case Op::LoadIdx: form.loadIdx(w, i); break;
      case Op::StoreIdx: form.storeIdx(w, i); break;
      case Op::If:
        regions.push_back({i, false});
        form.beginIf(w, i);
        break;
      case Op::Else:
        regions.back().hadElse = true;
        form.elseBranch(w, regions.back().id);
        break;
      case Op::EndIf:
        form.endIf(w, regions.back().id, regions.back().hadElse);
        regions.pop_back();
        break;
      case Op::Loop:
        loops.push_back(i);
        form.beginLoop(w, i);
        break;
      case Op::LoopTest: form.loopTest(w, loops.back(), i); break;
      case Op::EndLoop:
        form.endLoop(w, loops.back());
        loops.pop_back();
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
      case Op::ZeroSetHint: {
        auto opnd = [&](ValueId v) { return v == kNoValue ? std::string() : w.val(v); };
        def(form.pure(in.op, opnd(in.a), opnd(in.b), opnd(in.c)));
        break;
      }
    }
  }
  out.setSourceLine(0);
}

// ---- point semantics (value and gradient forms)

namespace {
std::string arrayIndex(const Walk& w, const Instr& in) {
  int first = in.ia;
  int g = w.layout.group[first];
  std::string idx = "hf_index(" + w.form.scalarOf(w.val(in.a)) + ", " + std::to_string(in.ib) + ")";
  int off = w.layout.offset[first];
  if (off) idx = std::to_string(off) + " + " + idx;
  return named("m", g) + "[" + idx + "]";
}

// An index outside the array reads NaN and writes nothing, as the CPU evaluators.
std::string indexOk(const Walk& w, const Instr& in) {
  return "hf_index_ok(" + w.form.scalarOf(w.val(in.a)) + ", " + std::to_string(in.ib) + ")";
}
}  // namespace

void Form::loadIdx(Walk& w, int id) const {
  const Instr& in = w.p.code[id];
  const std::string t = type();
  w.out.line(t + " " + w.val(id) + " = " + indexOk(w, in) + " ? " + arrayIndex(w, in) + " : " + t +
             "(hf_nan());");
}

void Form::storeIdx(Walk& w, int id) const {
  const Instr& in = w.p.code[id];
  w.out.line("if (" + indexOk(w, in) + ") " + arrayIndex(w, in) + " = " + w.val(in.b) + ";");
}

void Form::beginIf(Walk& w, int id) const {
  w.out.line("if (hf_truth(" + scalarOf(w.val(w.p.code[id].a)) + ")) {");
  w.out.indent();
}

void Form::elseBranch(Walk& w, int) const {
  w.out.dedent();
  w.out.line("} else {");
  w.out.indent();
}

void Form::endIf(Walk& w, int, bool) const {
  w.out.dedent();
  w.out.line("}");
}

void Form::beginLoop(Walk& w, int id) const {
  std::string n = std::to_string(id);
  w.out.line("bool ld" + n + " = false;");
  // cap bodies at most, and the test once more (docs/ray_methods.md, "Loop caps": a loop
  // that ends at that last test is not capped), as the CPU evaluators
  w.out.line("for (int it" + n + " = 0; it" + n + " <= " + std::to_string(w.capOf(id)) + "; ++it" +
             n + ") {");
  w.out.indent();
}

void Form::loopTest(Walk& w, int loopId, int id) const {
  const std::string n = std::to_string(loopId);
  w.out.line("if (!hf_truth(" + scalarOf(w.val(w.p.code[id].a)) + ")) { ld" + n +
             " = true; break; }");
  w.out.line("if (it" + n + " == " + std::to_string(w.capOf(loopId)) + ") break;");
}

void Form::endLoop(Walk& w, int loopId) const {
  w.out.dedent();
  w.out.line("}");
  w.out.line("if (!ld" + std::to_string(loopId) + ") hf_loop_cap_hit = hf_capped = true;");
}

}  // namespace hfc::glsl
