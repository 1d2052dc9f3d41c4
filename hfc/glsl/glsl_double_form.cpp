// The double value form (hf_value_d): every pure op in double with HyperFun semantics, the
// re-evaluation of a float sample with no finite value (docs/ray_methods.md, "Float
// overflow"). Helpers come from prelude/double.glsl; the ops GLSL has no double function for
// (exp and log reduced, the trigonometric and hyperbolic ones in float) are spelled there.
#include <cmath>
#include <cstdio>

#include "hfc/glsl/glsl_form.h"

namespace hfc::glsl {

std::string doubleLiteral(double v) {
  if (std::isnan(v)) return "hf_nan_d()";
  if (std::isinf(v))
    return v > 0 ? "double(uintBitsToFloat(0x7f800000u))" : "double(uintBitsToFloat(0xff800000u))";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.17g", std::fabs(v));
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  s += "LF";
  if (std::signbit(v) && v != 0.0) return "(-" + s + ")";
  return s;
}

namespace {

std::string dinfix(const std::string& a, const char* op, const std::string& b) {
  return "(" + a + " " + op + " " + b + ")";
}

class DoubleForm final : public Form {
 public:
  const char* type() const override { return "double"; }
  std::string zero() const override { return "0.0LF"; }
  std::string constant(double v) const override { return doubleLiteral(v); }
  std::string input(int i) const override {
    static const char* kAxis[3] = {"p.x", "p.y", "p.z"};
    return i >= 0 && i < 3 ? kAxis[i] : "0.0LF";
  }
  std::string param(int i, int aDim) const override {
    return i >= 0 && i < aDim ? "double(hf_a[" + std::to_string(i) + "])" : "0.0LF";
  }
  std::string pure(Op op, const std::string& a, const std::string& b,
                   const std::string& c) const override {
    switch (op) {
      case Op::Neg: return "(-" + a + ")";
      case Op::Add: return dinfix(a, "+", b);
      case Op::Sub: return dinfix(a, "-", b);
      case Op::Mul: return dinfix(a, "*", b);
      case Op::Div: return call("hf_div", a, b);
      case Op::Pow: return call("hf_pow", a, b);
      case Op::Square: return dinfix(a, "*", a);
      case Op::Sqrt: return call("hf_sqrt", a);
      case Op::Exp: return call("hf_exp", a);
      case Op::Log: return call("hf_log", a);
      case Op::Log10: return call("hf_log10", a);
      case Op::Sin: return call("hf_sin", a);
      case Op::Cos: return call("hf_cos", a);
      case Op::Tan: return call("hf_tan", a);
      case Op::Asin: return call("hf_asin", a);
      case Op::Acos: return call("hf_acos", a);
      case Op::Atan: return call("hf_atan", a);
      case Op::Atan2: return call("hf_atan2", a, b);
      case Op::Sinh: return call("hf_sinh", a);
      case Op::Cosh: return call("hf_cosh", a);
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
      case Op::Lt: return "double(" + a + " < " + b + ")";
      case Op::Le: return "double(" + a + " <= " + b + ")";
      case Op::Gt: return "double(" + a + " > " + b + ")";
      case Op::Ge: return "double(" + a + " >= " + b + ")";
      case Op::EqEps: return "double(abs(" + a + " - " + b + ") < 1e-6LF)";
      case Op::NeEps: return "double(abs(" + a + " - " + b + ") >= 1e-6LF)";
      case Op::And: return "double(hf_truth(" + a + ") && hf_truth(" + b + "))";
      case Op::Or: return "double(hf_truth(" + a + ") || hf_truth(" + b + "))";
      case Op::Not: return "double(!hf_truth(" + a + "))";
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
    unexpectedOp(op, "GLSL double value form");
  }
};

}  // namespace

const Form& doubleForm() {
  static const DoubleForm f;
  return f;
}

}  // namespace hfc::glsl
