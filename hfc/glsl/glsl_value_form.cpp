// The value form: every pure op in float with HyperFun semantics (hf_value, hf_attrs).
// Division is plain on the GPU (no strictness); helpers come from prelude/value.glsl.
#include "hfc/glsl/glsl_form.h"

namespace hfc::glsl {
namespace {

std::string infix(const std::string& a, const char* op, const std::string& b) {
  return "(" + a + " " + op + " " + b + ")";
}

class ValueForm final : public Form {
 public:
  const char* type() const override { return "float"; }
  std::string zero() const override { return "0.0"; }
  std::string constant(double v) const override { return floatLiteral(v); }
  std::string input(int i) const override {
    static const char* kAxis[3] = {"p.x", "p.y", "p.z"};
    return i >= 0 && i < 3 ? kAxis[i] : "0.0";
  }
  std::string param(int i, int aDim) const override {
    return i >= 0 && i < aDim ? "hf_a[" + std::to_string(i) + "]" : "0.0";
  }
  std::string pure(Op op, const std::string& a, const std::string& b,
                   const std::string& c) const override {
    switch (op) {
      case Op::Neg: return "(-" + a + ")";
      case Op::Add: return infix(a, "+", b);
      case Op::Sub: return infix(a, "-", b);
      case Op::Mul: return infix(a, "*", b);
      case Op::Div: return call("hf_div", a, b);
      case Op::Pow: return call("hf_pow", a, b);
      case Op::Square: return infix(a, "*", a);
      case Op::Sqrt: return call("hf_sqrt", a);
      case Op::Exp: return call("exp", a);
      case Op::Log: return call("hf_log", a);
      case Op::Log10: return call("hf_log10", a);
      case Op::Sin: return call("sin", a);
      case Op::Cos: return call("cos", a);
      case Op::Tan: return call("tan", a);
      case Op::Asin: return call("asin", a);
      case Op::Acos: return call("acos", a);
      case Op::Atan: return call("atan", a);
      case Op::Atan2: return call("hf_atan2", a, b);
      case Op::Sinh: return call("sinh", a);
      case Op::Cosh: return call("cosh", a);
      case Op::Tanh: return call("hf_tanh", a);
      case Op::Abs: return call("abs", a);
      case Op::Min: return call("min", a, b);
      case Op::Max: return call("max", a, b);
      case Op::Floor: return call("floor", a);
      case Op::Ceil: return call("ceil", a);
      case Op::Trunc: return call("trunc", a);
      case Op::Frac: return call("hf_frac", a);
      case Op::Round: return call("hf_round", a);
      case Op::Fmod: return call("hf_fmod", a, b);
      case Op::ROr: return call("hf_ror", a, b);
      case Op::RAnd: return call("hf_rand", a, b);
      case Op::RSub: return call("hf_rsub", a, b);
      case Op::Lt: return "float(" + a + " < " + b + ")";
      case Op::Le: return "float(" + a + " <= " + b + ")";
      case Op::Gt: return "float(" + a + " > " + b + ")";
      case Op::Ge: return "float(" + a + " >= " + b + ")";
      case Op::EqEps: return "float(abs(" + a + " - " + b + ") < HF_EPS)";
      case Op::NeEps: return "float(abs(" + a + " - " + b + ") >= HF_EPS)";
      case Op::And: return "float(hf_truth(" + a + ") && hf_truth(" + b + "))";
      case Op::Or: return "float(hf_truth(" + a + ") || hf_truth(" + b + "))";
      case Op::Not: return "float(!hf_truth(" + a + "))";
      case Op::Select: return "(hf_truth(" + a + ") ? " + b + " : " + c + ")";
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
    unexpectedOp(op, "GLSL value form");
  }
};

}  // namespace

const Form& valueForm() {
  static const ValueForm f;
  return f;
}

}  // namespace hfc::glsl
