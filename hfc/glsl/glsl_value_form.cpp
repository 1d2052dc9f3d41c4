// The value form: every pure op with HyperFun semantics, in float (hf_value, hf_attrs;
// helpers from prelude/value.glsl) and in double (hf_value_d, the re-evaluation of a float
// sample with no finite value, docs/ray_methods.md "Float overflow"; helpers from
// prelude/double.glsl, where exp and log are reduced and the trigonometric and hyperbolic
// ops go through float). Division is plain on the GPU (no strictness).
#include "hfc/glsl/glsl_form.h"
#include "hfc/glsl/glsl_precision.h"

namespace hfc::glsl {
namespace {

std::string infix(const std::string& a, const char* op, const std::string& b) {
  return "(" + a + " " + op + " " + b + ")";
}

class ValueForm final : public Form {
 public:
  explicit ValueForm(const Precision& pr) : pr_(pr) {}
  const char* type() const override { return pr_.scalar; }
  std::string zero() const override { return pr_.zero; }
  std::string constant(double v) const override { return pr_.literal(v); }
  std::string input(int i) const override {
    static const char* kAxis[3] = {"p.x", "p.y", "p.z"};
    return i >= 0 && i < 3 ? kAxis[i] : pr_.zero;
  }
  std::string param(int i, int aDim) const override {
    return i >= 0 && i < aDim ? pr_.param(i) : pr_.zero;
  }
  std::string pure(Op op, const std::string& a, const std::string& b,
                   const std::string& c) const override {
    const std::string t = pr_.scalar, eps = pr_.eps;
    auto lib = [&](const char* f, const std::string& x) {
      return call(pr_.transcendental(f).c_str(), x);
    };
    switch (op) {
      case Op::Neg: return "(-" + a + ")";
      case Op::Add: return infix(a, "+", b);
      case Op::Sub: return infix(a, "-", b);
      case Op::Mul: return infix(a, "*", b);
      case Op::Div: return call("hf_div", a, b);
      case Op::Pow: return call("hf_pow", a, b);
      case Op::Square: return infix(a, "*", a);
      case Op::Sqrt: return call("hf_sqrt", a);
      case Op::Exp: return lib("exp", a);
      case Op::Log: return call("hf_log", a);
      case Op::Log10: return call("hf_log10", a);
      case Op::Sin: return lib("sin", a);
      case Op::Cos: return lib("cos", a);
      case Op::Tan: return lib("tan", a);
      case Op::Asin: return lib("asin", a);
      case Op::Acos: return lib("acos", a);
      case Op::Atan: return lib("atan", a);
      case Op::Atan2: return call("hf_atan2", a, b);
      case Op::Sinh: return lib("sinh", a);
      case Op::Cosh: return lib("cosh", a);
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
      case Op::Lt: return t + "(" + a + " < " + b + ")";
      case Op::Le: return t + "(" + a + " <= " + b + ")";
      case Op::Gt: return t + "(" + a + " > " + b + ")";
      case Op::Ge: return t + "(" + a + " >= " + b + ")";
      case Op::EqEps: return t + "(abs(" + a + " - " + b + ") < " + eps + ")";
      case Op::NeEps: return t + "(abs(" + a + " - " + b + ") >= " + eps + ")";
      case Op::And: return t + "(hf_truth(" + a + ") && hf_truth(" + b + "))";
      case Op::Or: return t + "(hf_truth(" + a + ") || hf_truth(" + b + "))";
      case Op::Not: return t + "(!hf_truth(" + a + "))";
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
    unexpectedOp(op, pr_.isDouble ? "GLSL double value form" : "GLSL value form");
  }

 private:
  const Precision& pr_;
};

}  // namespace

const Form& valueForm() {
  static const ValueForm f(floatPrecision());
  return f;
}

const Form& doubleForm() {
  static const ValueForm f(doublePrecision());
  return f;
}

}  // namespace hfc::glsl
