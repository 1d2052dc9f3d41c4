// The double gradient form (hf_gradient_d): the gradient form's forward mode in dvec4 duals
// (d/dx, d/dy, d/dz, value), for the normal where the float gradient is not finite
// (docs/ray_methods.md, "Float overflow"). Helpers: prelude/double_dual.glsl, overloads of
// the dual helpers on the double value helpers of prelude/double.glsl.
#include "hfc/glsl/glsl_form.h"

namespace hfc::glsl {
namespace {

// An op whose derivative is zero: the double value form on the .w parts.
std::string dflat(const std::string& valueExpr) { return "hf_dc(" + valueExpr + ")"; }

class DoubleGradientForm final : public Form {
 public:
  const char* type() const override { return "dvec4"; }
  std::string zero() const override { return "dvec4(0.0LF)"; }
  std::string constant(double v) const override { return "hf_dc(" + doubleLiteral(v) + ")"; }
  std::string input(int i) const override {
    static const char* kAxis[3] = {"dvec4(1.0LF, 0.0LF, 0.0LF, p.x)",
                                   "dvec4(0.0LF, 1.0LF, 0.0LF, p.y)",
                                   "dvec4(0.0LF, 0.0LF, 1.0LF, p.z)"};
    return i >= 0 && i < 3 ? kAxis[i] : "dvec4(0.0LF)";
  }
  std::string param(int i, int aDim) const override {
    return i >= 0 && i < aDim ? "hf_dc(double(hf_a[" + std::to_string(i) + "]))" : "dvec4(0.0LF)";
  }
  std::string scalarOf(const std::string& v) const override { return v + ".w"; }

  std::string pure(Op op, const std::string& a, const std::string& b,
                   const std::string& c) const override {
    const std::string aw = a + ".w", bw = b + ".w";
    switch (op) {
      case Op::Neg: return "(-" + a + ")";
      case Op::Add: return "(" + a + " + " + b + ")";
      case Op::Sub: return "(" + a + " - " + b + ")";
      case Op::Mul: return call("hf_dmul", a, b);
      case Op::Div: return call("hf_ddiv", a, b);
      case Op::Pow: return call("hf_dpow", a, b);
      case Op::Square: return call("hf_dsquare", a);
      case Op::Sqrt: return call("hf_dsqrt", a);
      case Op::Exp: return call("hf_dexp", a);
      case Op::Log: return call("hf_dlog", a);
      case Op::Log10: return call("hf_dlog10", a);
      case Op::Sin: return call("hf_dsin", a);
      case Op::Cos: return call("hf_dcos", a);
      case Op::Tan: return call("hf_dtan", a);
      case Op::Asin: return call("hf_dasin", a);
      case Op::Acos: return call("hf_dacos", a);
      case Op::Atan: return call("hf_datan", a);
      case Op::Atan2: return call("hf_datan2", a, b);
      case Op::Sinh: return call("hf_dsinh", a);
      case Op::Cosh: return call("hf_dcosh", a);
      case Op::Tanh: return call("hf_dtanh", a);
      case Op::Abs: return call("hf_dabs", a);
      case Op::Min: return call("hf_dmin", a, b);
      case Op::Max: return call("hf_dmax", a, b);
      case Op::Floor: return dflat("floor(" + aw + ")");
      case Op::Ceil: return dflat("ceil(" + aw + ")");
      case Op::Trunc: return dflat("trunc(" + aw + ")");
      case Op::Round: return dflat("hf_round(" + aw + ")");
      case Op::Frac: return call("hf_dfrac", a);
      case Op::Fmod: return call("hf_dfmod", a, b);
      case Op::ROr: return call("hf_dror", a, b);
      case Op::RAnd: return call("hf_drand", a, b);
      case Op::RSub: return call("hf_drsub", a, b);
      case Op::Lt: return dflat("double(" + aw + " < " + bw + ")");
      case Op::Le: return dflat("double(" + aw + " <= " + bw + ")");
      case Op::Gt: return dflat("double(" + aw + " > " + bw + ")");
      case Op::Ge: return dflat("double(" + aw + " >= " + bw + ")");
      case Op::EqEps: return dflat("double(abs(" + aw + " - " + bw + ") < 1e-6LF)");
      case Op::NeEps: return dflat("double(abs(" + aw + " - " + bw + ") >= 1e-6LF)");
      case Op::And: return dflat("double(hf_truth(" + aw + ") && hf_truth(" + bw + "))");
      case Op::Or: return dflat("double(hf_truth(" + aw + ") || hf_truth(" + bw + "))");
      case Op::Not: return dflat("double(!hf_truth(" + aw + "))");
      case Op::Select: return "(hf_truth(" + aw + ") ? " + b + " : " + c + ")";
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
    unexpectedOp(op, "GLSL double gradient form");
  }
};

}  // namespace

const Form& doubleGradientForm() {
  static const DoubleGradientForm f;
  return f;
}

}  // namespace hfc::glsl
