// The interval form (hf_interval): vec2 enclosures over a box. Pure ops go to the sound
// helpers of prelude/interval.glsl. Control flow is three-valued: an undecided condition runs
// both branches and hulls every slot they store; a loop runs while its condition may hold (up
// to the cap) and leaves with the hull of every state at which it may have left. An index
// that spans several elements reads their hull and widens each element it may write.
#include "hfc/glsl/glsl_form.h"

#include <cmath>

namespace hfc::glsl {
namespace {

class IntervalForm final : public Form {
 public:
  const char* type() const override { return "vec2"; }
  std::string zero() const override { return "vec2(0.0)"; }
  std::string constant(double v) const override {
    float f = static_cast<float>(v);
    if (std::isnan(v)) return "hf_inoval()";  // an index the lowering found out of range
    if (static_cast<double>(f) == v || std::isinf(f)) return "vec2(" + floatLiteral(v) + ")";
    // v is not a float: enclose it by its two float neighbours
    float lo = f < v ? f : std::nextafter(f, -INFINITY);
    float hi = f > v ? f : std::nextafter(f, INFINITY);
    return "vec2(" + floatLiteral(lo) + ", " + floatLiteral(hi) + ")";
  }
  std::string input(int i) const override {
    static const char* kAxis[3] = {"vec2(lo.x, hi.x)", "vec2(lo.y, hi.y)", "vec2(lo.z, hi.z)"};
    return i >= 0 && i < 3 ? kAxis[i] : "vec2(0.0)";  // no such coordinate: 0, as the value form
  }
  std::string param(int i, int aDim) const override {
    return i >= 0 && i < aDim ? "vec2(hf_a[" + std::to_string(i) + "])" : "vec2(0.0)";
  }
  std::string pure(Op op, const std::string& a, const std::string& b,
                   const std::string& c) const override {
    switch (op) {
      case Op::Neg: return call("hf_ineg", a);
      case Op::Add: return call("hf_iadd", a, b);
      case Op::Sub: return call("hf_isub", a, b);
      case Op::Mul: return call("hf_imul", a, b);
      case Op::Div: return call("hf_idiv", a, b);
      case Op::Pow: return call("hf_ipow", a, b);
      case Op::Square: return call("hf_isquare", a);
      case Op::Sqrt: return call("hf_isqrt", a);
      case Op::Exp: return call("hf_iexp", a);
      case Op::Log: return call("hf_ilog", a);
      case Op::Log10: return call("hf_ilog10", a);
      case Op::Sin: return call("hf_isin", a);
      case Op::Cos: return call("hf_icos", a);
      case Op::Tan: return call("hf_itan", a);
      case Op::Asin: return call("hf_iasin", a);
      case Op::Acos: return call("hf_iacos", a);
      case Op::Atan: return call("hf_iatan", a);
      case Op::Atan2: return call("hf_iatan2", a, b);
      case Op::Sinh: return call("hf_isinh", a);
      case Op::Cosh: return call("hf_icosh", a);
      case Op::Tanh: return call("hf_itanh", a);
      case Op::Abs: return call("hf_iabs", a);
      case Op::Min: return call("hf_imin", a, b);
      case Op::Max: return call("hf_imax", a, b);
      case Op::Floor: return call("hf_ifloor", a);
      case Op::Ceil: return call("hf_iceil", a);
      case Op::Trunc: return call("hf_itrunc", a);
      case Op::Frac: return call("hf_ifrac", a);
      case Op::Round: return call("hf_iround", a);
      case Op::Fmod: return call("hf_ifmod", a, b);
      case Op::ROr: return call("hf_iror", a, b);
      case Op::RAnd: return call("hf_irand", a, b);
      case Op::RSub: return call("hf_irsub", a, b);
      case Op::Lt: return call("hf_ilt", a, b);
      case Op::Le: return call("hf_ile", a, b);
      case Op::Gt: return call("hf_ilt", b, a);
      case Op::Ge: return call("hf_ile", b, a);
      case Op::EqEps: return call("hf_ieq", a, b);
      case Op::NeEps: return call("hf_ine", a, b);
      case Op::And: return call("hf_iand", a, b);
      case Op::Or: return call("hf_ior", a, b);
      case Op::Not: return call("hf_inot", a);
      case Op::Select: return "hf_iselect(" + a + ", " + b + ", " + c + ")";
      case Op::ZeroSetHint: return a;
      case Op::Const:
      case Op::Input:
      case Op::Param:
      case Op::LoadVar:
      case Op::StoreVar:
      case Op::LoadIdx:
      case Op::StoreIdx:
      case Op::If:
      case Op::Else:
      case Op::EndIf:
      case Op::Loop:
      case Op::LoopTest:
      case Op::EndLoop: break;  // the walker writes these itself
    }
    unexpectedOp(op, "GLSL interval form");
  }

  void loadIdx(Walk& w, int id) const override;
  void storeIdx(Walk& w, int id) const override;
  void beginIf(Walk& w, int id) const override;
  void elseBranch(Walk& w, int ifId) const override;
  void endIf(Walk& w, int ifId, bool hadElse) const override;
  void beginLoop(Walk& w, int id) const override;
  void loopTest(Walk& w, int loopId, int id) const override;
  void endLoop(Walk& w, int loopId) const override;
};

// k<id>lo/k<id>hi: the element range [lo, hi] (0-based, in the group) an index may reach.
std::string indexRange(Walk& w, int id) {
  const Instr& in = w.p.code[id];
  std::string n = std::to_string(id), size = std::to_string(in.ib);
  std::string off = std::to_string(w.layout.offset[in.ia]);
  w.out.line("int k" + n + "lo = " + off + " + hf_index(" + w.val(in.a) + ".x, " + size + ");");
  w.out.line("int k" + n + "hi = " + off + " + hf_index(" + w.val(in.a) + ".y, " + size + ");");
  return named("m", w.layout.group[in.ia]);
}

void IntervalForm::loadIdx(Walk& w, int id) const {
  std::string arr = indexRange(w, id), n = std::to_string(id), v = w.val(id);
  const Instr& in = w.p.code[id];
  w.out.line("vec2 " + v + " = " + arr + "[k" + n + "lo];");
  w.out.line("for (int k" + n + " = k" + n + "lo + 1; k" + n + " <= k" + n + "hi; ++k" + n + ") " +
             v + " = hf_ihull(" + v + ", " + arr + "[k" + n + "]);");
  // an index wholly outside the array reads no value (the point forms' NaN)
  const std::string idx = w.val(in.a), size = std::to_string(in.ib);
  w.out.line("if (floor(" + idx + ".y + 0.5) < 1.0 || floor(" + idx + ".x + 0.5) > float(" + size +
             ")) " + v + " = hf_inoval();");
}

void IntervalForm::storeIdx(Walk& w, int id) const {
  std::string arr = indexRange(w, id), n = std::to_string(id), v = w.val(w.p.code[id].b);
  w.out.line("if (k" + n + "lo == k" + n + "hi) " + arr + "[k" + n + "lo] = " + v + ";");
  w.out.line("else for (int k" + n + " = k" + n + "lo; k" + n + " <= k" + n + "hi; ++k" + n + ") " +
             arr + "[k" + n + "] = hf_ihull(" + arr + "[k" + n + "], " + v + ");");
}

// Per If: c<id> (truth 0/1/2), sv<id>_<slot> (state before), th<id>_<slot> (then result).
void IntervalForm::beginIf(Walk& w, int id) const {
  std::string n = std::to_string(id);
  w.out.line("int c" + n + " = hf_itruth(" + w.val(w.p.code[id].a) + ");");
  for (int s : w.written[id])
    w.out.line("vec2 sv" + n + "_" + std::to_string(s) + " = " + w.slot(s) + ";");
  w.out.line("if (c" + n + " != 0) {");
  w.out.indent();
}

void IntervalForm::elseBranch(Walk& w, int ifId) const {
  std::string n = std::to_string(ifId);
  w.out.dedent();
  w.out.line("}");
  for (int s : w.written[ifId])
    w.out.line("vec2 th" + n + "_" + std::to_string(s) + " = " + w.slot(s) + ";");
  w.out.line("if (c" + n + " != 1) {");
  w.out.indent();
  for (int s : w.written[ifId]) w.out.line(w.slot(s) + " = sv" + n + "_" + std::to_string(s) + ";");
}

void IntervalForm::endIf(Walk& w, int ifId, bool hadElse) const {
  std::string n = std::to_string(ifId);
  w.out.dedent();
  w.out.line("}");
  if (w.written[ifId].empty()) return;
  w.out.line("if (c" + n + " == 2) {");
  w.out.indent();
  for (int s : w.written[ifId])
    w.out.line(w.slot(s) + " = hf_ihull(" + w.slot(s) + ", " + (hadElse ? "th" : "sv") + n + "_" +
               std::to_string(s) + ");");
  w.out.dedent();
  w.out.line("}");
}

// Per Loop: ld<id> (left for sure), la<id> (some exit state recorded), lx<id>_<slot> (hull
// of the exit states).
void IntervalForm::beginLoop(Walk& w, int id) const {
  std::string n = std::to_string(id);
  w.out.line("bool ld" + n + " = false;");
  w.out.line("bool la" + n + " = false;");
  for (int s : w.written[id])
    w.out.line("vec2 lx" + n + "_" + std::to_string(s) + " = " + w.slot(s) + ";");
  w.out.line("for (int it" + n + " = 0; it" + n + " <= " + std::to_string(w.capOf(id)) + "; ++it" +
             n + ") {");
  w.out.indent();
}

void IntervalForm::loopTest(Walk& w, int loopId, int id) const {
  std::string n = std::to_string(loopId), t = "ct" + std::to_string(id);
  w.out.line("int " + t + " = hf_itruth(" + w.val(w.p.code[id].a) + ");");
  w.out.line("if (" + t + " != 1) {");
  w.out.indent();
  for (int s : w.written[loopId]) {
    std::string x = "lx" + n + "_" + std::to_string(s);
    w.out.line(x + " = la" + n + " ? hf_ihull(" + x + ", " + w.slot(s) + ") : " + w.slot(s) + ";");
  }
  w.out.line("la" + n + " = true;");
  w.out.dedent();
  w.out.line("}");
  w.out.line("if (" + t + " == 0) { ld" + n + " = true; break; }");
  w.out.line("if (it" + n + " == " + std::to_string(w.capOf(loopId)) + ") break;");
}

void IntervalForm::endLoop(Walk& w, int loopId) const {
  std::string n = std::to_string(loopId);
  w.out.dedent();
  w.out.line("}");
  w.out.line("if (!ld" + n + ") hf_loop_cap_hit = hf_capped = true;");
  for (int s : w.written[loopId]) {
    std::string x = "lx" + n + "_" + std::to_string(s);
    w.out.line(w.slot(s) + " = ld" + n + " ? " + x + " : (la" + n + " ? hf_ihull(" + x + ", " +
               w.slot(s) + ") : " + w.slot(s) + ");");
  }
}

}  // namespace

const Form& intervalForm() {
  static const IntervalForm f;
  return f;
}

}  // namespace hfc::glsl
