// The interval form (hf_interval): vec2 enclosures over a box. Pure ops go to the sound
// helpers of prelude/interval.glsl. Control flow is three-valued: an undecided condition runs
// both branches and hulls every slot they store; a loop runs while its condition may hold (up
// to the cap) and leaves with the hull of every state at which it may have left. An index
// that spans several elements reads their hull and widens each element it may write.
#include "hfc/glsl/glsl_form.h"

#include <cmath>

namespace hfc::glsl {
namespace {

std::string call(const char* f, const std::string& a) { return std::string(f) + "(" + a + ")"; }
std::string call(const char* f, const std::string& a, const std::string& b) {
  return std::string(f) + "(" + a + ", " + b + ")";
}

const char* helper(Op op) {
  switch (op) {
    case Op::Neg: return "hf_ineg";
    case Op::Add: return "hf_iadd";
    case Op::Sub: return "hf_isub";
    case Op::Mul: return "hf_imul";
    case Op::Div: return "hf_idiv";
    case Op::Pow: return "hf_ipow";
    case Op::Square: return "hf_isquare";
    case Op::Sqrt: return "hf_isqrt";
    case Op::Exp: return "hf_iexp";
    case Op::Log: return "hf_ilog";
    case Op::Log10: return "hf_ilog10";
    case Op::Sin: return "hf_isin";
    case Op::Cos: return "hf_icos";
    case Op::Tan: return "hf_itan";
    case Op::Asin: return "hf_iasin";
    case Op::Acos: return "hf_iacos";
    case Op::Atan: return "hf_iatan";
    case Op::Atan2: return "hf_iatan2";
    case Op::Sinh: return "hf_isinh";
    case Op::Cosh: return "hf_icosh";
    case Op::Tanh: return "hf_itanh";
    case Op::Abs: return "hf_iabs";
    case Op::Min: return "hf_imin";
    case Op::Max: return "hf_imax";
    case Op::Floor: return "hf_ifloor";
    case Op::Ceil: return "hf_iceil";
    case Op::Trunc: return "hf_itrunc";
    case Op::Frac: return "hf_ifrac";
    case Op::Round: return "hf_iround";
    case Op::Fmod: return "hf_ifmod";
    case Op::ROr: return "hf_iror";
    case Op::RAnd: return "hf_irand";
    case Op::RSub: return "hf_irsub";
    case Op::Lt: return "hf_ilt";
    case Op::Le: return "hf_ile";
    case Op::EqEps: return "hf_ieq";
    case Op::NeEps: return "hf_ine";
    case Op::And: return "hf_iand";
    case Op::Or: return "hf_ior";
    case Op::Not: return "hf_inot";
    default: return nullptr;
  }
}

class IntervalForm final : public Form {
 public:
  const char* type() const override { return "vec2"; }
  std::string zero() const override { return "vec2(0.0)"; }
  std::string constant(double v) const override {
    float f = static_cast<float>(v);
    if (static_cast<double>(f) == v || std::isnan(v) || std::isinf(f))
      return "vec2(" + floatLiteral(v) + ")";
    // v is not a float: enclose it by its two float neighbours
    float lo = f < v ? f : std::nextafter(f, -INFINITY);
    float hi = f > v ? f : std::nextafter(f, INFINITY);
    return "vec2(" + floatLiteral(lo) + ", " + floatLiteral(hi) + ")";
  }
  std::string input(int i) const override {
    static const char* kAxis[3] = {"vec2(lo.x, hi.x)", "vec2(lo.y, hi.y)", "vec2(lo.z, hi.z)"};
    return i >= 0 && i < 3 ? kAxis[i] : "vec2(0.0)";
  }
  std::string param(int i, int aDim) const override {
    return i >= 0 && i < aDim ? "vec2(hf_a[" + std::to_string(i) + "])" : "vec2(0.0)";
  }
  std::string pure(Op op, const std::string& a, const std::string& b,
                   const std::string& c) const override {
    switch (op) {
      case Op::Gt: return call("hf_ilt", b, a);
      case Op::Ge: return call("hf_ile", b, a);
      case Op::Select: return "hf_iselect(" + a + ", " + b + ", " + c + ")";
      case Op::ZeroSetHint: return a;
      default: break;
    }
    const char* h = helper(op);
    if (!h) return "vec2(-HF_BIG, HF_BIG) /* unsupported op */";
    return opInfo(op).arity == 1 ? call(h, a) : call(h, a, b);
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
  w.out.line("vec2 " + v + " = " + arr + "[k" + n + "lo];");
  w.out.line("for (int k" + n + " = k" + n + "lo + 1; k" + n + " <= k" + n + "hi; ++k" + n + ") " +
             v + " = hf_ihull(" + v + ", " + arr + "[k" + n + "]);");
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
  for (int s : w.written[id]) w.out.line("vec2 sv" + n + "_" + std::to_string(s) + " = " + w.slot(s) + ";");
  w.out.line("if (c" + n + " != 0) {");
  w.out.indent();
}

void IntervalForm::elseBranch(Walk& w, int ifId) const {
  std::string n = std::to_string(ifId);
  w.out.dedent();
  w.out.line("}");
  for (int s : w.written[ifId]) w.out.line("vec2 th" + n + "_" + std::to_string(s) + " = " + w.slot(s) + ";");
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
  for (int s : w.written[id]) w.out.line("vec2 lx" + n + "_" + std::to_string(s) + " = " + w.slot(s) + ";");
  w.out.line("for (int it" + n + " = 0; it" + n + " < " + std::to_string(w.capOf(id)) + "; ++it" +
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
}

void IntervalForm::endLoop(Walk& w, int loopId) const {
  std::string n = std::to_string(loopId);
  w.out.dedent();
  w.out.line("}");
  w.out.line("if (!ld" + n + ") hf_loop_cap_hit = true;");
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
