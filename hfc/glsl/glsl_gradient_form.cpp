// The gradient form: forward mode with duals (d/dx, d/dy, d/dz, value); the derivative of
// every op, as the CPU gradient evaluator takes it. In vec4 (hf_gradient; helpers:
// prelude/dual.glsl) and in dvec4 (hf_gradient_d, for the normal where the float gradient is
// not finite, docs/ray_methods.md "Float overflow"; helpers: prelude/double_dual.glsl,
// overloads of the dual helpers on the double value helpers of prelude/double.glsl).
#include "hfc/glsl/glsl_form.h"
#include "hfc/glsl/glsl_precision.h"

namespace hfc::glsl {
namespace {

// An op whose derivative is zero: the value form on the .w parts.
std::string flat(const std::string& valueExpr) { return "hf_dc(" + valueExpr + ")"; }

class GradientForm final : public Form {
 public:
  explicit GradientForm(const Precision& pr) : pr_(pr) {}
  const char* type() const override { return pr_.dual; }
  std::string zero() const override { return std::string(pr_.dual) + "(" + pr_.zero + ")"; }
  std::string constant(double v) const override { return "hf_dc(" + pr_.literal(v) + ")"; }
  std::string input(int i) const override {
    if (i < 0 || i >= 3) return zero();
    static const char* kAxis[3] = {"p.x", "p.y", "p.z"};
    std::string d = std::string(pr_.dual) + "(";
    for (int k = 0; k < 3; ++k) d += std::string(k == i ? pr_.one : pr_.zero) + ", ";
    return d + kAxis[i] + ")";
  }
  std::string param(int i, int aDim) const override {
    return i >= 0 && i < aDim ? "hf_dc(" + pr_.param(i) + ")" : zero();
  }
  std::string scalarOf(const std::string& v) const override { return v + ".w"; }

  std::string pure(Op op, const std::string& a, const std::string& b,
                   const std::string& c) const override {
    const std::string aw = a + ".w", bw = b + ".w", t = pr_.scalar, eps = pr_.eps;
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
      case Op::Floor: return flat("floor(" + aw + ")");
      case Op::Ceil: return flat("ceil(" + aw + ")");
      case Op::Trunc: return flat("trunc(" + aw + ")");
      case Op::Round: return flat("hf_round(" + aw + ")");
      case Op::Frac: return call("hf_dfrac", a);
      case Op::Fmod: return call("hf_dfmod", a, b);
      case Op::ROr: return call("hf_dror", a, b);
      case Op::RAnd: return call("hf_drand", a, b);
      case Op::RSub: return call("hf_drsub", a, b);
      case Op::Lt: return flat(t + "(" + aw + " < " + bw + ")");
      case Op::Le: return flat(t + "(" + aw + " <= " + bw + ")");
      case Op::Gt: return flat(t + "(" + aw + " > " + bw + ")");
      case Op::Ge: return flat(t + "(" + aw + " >= " + bw + ")");
      case Op::EqEps: return flat(t + "(abs(" + aw + " - " + bw + ") < " + eps + ")");
      case Op::NeEps: return flat(t + "(abs(" + aw + " - " + bw + ") >= " + eps + ")");
      case Op::And: return flat(t + "(hf_truth(" + aw + ") && hf_truth(" + bw + "))");
      case Op::Or: return flat(t + "(hf_truth(" + aw + ") || hf_truth(" + bw + "))");
      case Op::Not: return flat(t + "(!hf_truth(" + aw + "))");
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
    unexpectedOp(op, pr_.isDouble ? "GLSL double gradient form" : "GLSL gradient form");
  }

 private:
  const Precision& pr_;
};

}  // namespace

const Form& gradientForm() {
  static const GradientForm f(floatPrecision());
  return f;
}

const Form& doubleGradientForm() {
  static const GradientForm f(doublePrecision());
  return f;
}

}  // namespace hfc::glsl
