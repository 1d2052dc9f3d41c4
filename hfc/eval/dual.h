// Forward-mode dual numbers (value + d/dx1..3) with the derivative of every pure op. The
// value is computed by hfPureOp (so it and its domain errors equal the point evaluator's);
// non-differentiable points get a defined subgradient (documented in docs/ops.md).
#pragma once

#include <cmath>

#include "hfc/eval/hf_math.h"

namespace hfc {

struct Dual {
  double v = 0.0;
  double d[3] = {0, 0, 0};
};

namespace dual_detail {
// r = ka*a' + kb*b'
inline void lin(Dual& r, double ka, const Dual& a, double kb, const Dual& b) {
  for (int i = 0; i < 3; ++i) r.d[i] = ka * a.d[i] + kb * b.d[i];
}
inline void scale(Dual& r, double k, const Dual& a) {
  for (int i = 0; i < 3; ++i) r.d[i] = k * a.d[i];
}
inline void copyD(Dual& r, const Dual& a) {
  for (int i = 0; i < 3; ++i) r.d[i] = a.d[i];
}
// d(sqrt(a^2+b^2)) coefficients: (a/r, b/r), 0 at r = 0.
inline void radial(double a, double b, double& ka, double& kb) {
  double r = std::sqrt(a * a + b * b);
  if (r > 0) {
    ka = a / r;
    kb = b / r;
  } else {
    ka = kb = 0.0;
  }
}
}  // namespace dual_detail

inline Dual dualOp(Op op, const Dual& a, const Dual& b, const Dual& c, DomainErr& err) {
  using namespace dual_detail;
  Dual r;
  r.v = hfPureOp(op, a.v, b.v, c.v, err);
  switch (op) {
    case Op::Neg: scale(r, -1.0, a); break;
    case Op::Add: lin(r, 1, a, 1, b); break;
    case Op::Sub: lin(r, 1, a, -1, b); break;
    case Op::Mul: lin(r, b.v, a, a.v, b); break;
    case Op::Div: lin(r, 1.0 / b.v, a, -a.v / (b.v * b.v), b); break;
    case Op::Pow: {
      if (std::fabs(a.v) < kEps) break;  // value 0 near a zero base
      if (hfPowIsIntegral(b.v)) {
        double n = hfRound(std::fabs(b.v));
        if (n == 0) break;
        double e = b.v < 0 ? -n : n;  // value a^e; exponent locally constant
        scale(r, e * std::pow(a.v, e - 1.0), a);
      } else if (a.v > 0) {
        lin(r, b.v * r.v / a.v, a, r.v * std::log(a.v), b);
      }
      break;
    }
    case Op::Square: scale(r, 2.0 * a.v, a); break;
    case Op::Sqrt: scale(r, r.v > 0 ? 0.5 / r.v : 0.0, a); break;
    case Op::Exp: scale(r, r.v, a); break;
    case Op::Log: scale(r, 1.0 / a.v, a); break;
    case Op::Log10: scale(r, 1.0 / (a.v * std::log(10.0)), a); break;
    case Op::Sin: scale(r, std::cos(a.v), a); break;
    case Op::Cos: scale(r, -std::sin(a.v), a); break;
    case Op::Tan: {
      double cs = std::cos(a.v);
      scale(r, 1.0 / (cs * cs), a);
      break;
    }
    case Op::Asin:
    case Op::Acos: {
      double q = 1.0 - a.v * a.v;
      double k = q > 0 ? 1.0 / std::sqrt(q) : 0.0;
      scale(r, op == Op::Asin ? k : -k, a);
      break;
    }
    case Op::Atan: scale(r, 1.0 / (1.0 + a.v * a.v), a); break;
    case Op::Atan2: {
      double q = a.v * a.v + b.v * b.v;
      if (q > 0) lin(r, b.v / q, a, -a.v / q, b);
      break;
    }
    case Op::Sinh: scale(r, std::cosh(a.v), a); break;
    case Op::Cosh: scale(r, std::sinh(a.v), a); break;
    case Op::Tanh: scale(r, 1.0 - r.v * r.v, a); break;
    case Op::Abs: scale(r, a.v > 0 ? 1.0 : (a.v < 0 ? -1.0 : 0.0), a); break;
    case Op::Min:  // at a tie the mean of both derivatives (symmetric: smooth blends stay exact)
      if (a.v == b.v)
        lin(r, 0.5, a, 0.5, b);
      else
        copyD(r, a.v < b.v ? a : b);
      break;
    case Op::Max:
      if (a.v == b.v)
        lin(r, 0.5, a, 0.5, b);
      else
        copyD(r, a.v > b.v ? a : b);
      break;
    case Op::Frac: copyD(r, a); break;
    case Op::Fmod: lin(r, 1.0, a, -hfTrunc(a.v / b.v), b); break;
    case Op::ROr:
    case Op::RAnd:
    case Op::RSub: {
      double ka, kb;
      radial(a.v, b.v, ka, kb);
      if (op == Op::ROr)
        lin(r, 1 + ka, a, 1 + kb, b);
      else if (op == Op::RAnd)
        lin(r, 1 - ka, a, 1 - kb, b);
      else
        lin(r, 1 - ka, a, -1 - kb, b);
      break;
    }
    case Op::Select: copyD(r, hfTruth(a.v) ? b : c); break;
    case Op::ZeroSetHint: copyD(r, a); break;
    case Op::Floor:
    case Op::Ceil:
    case Op::Trunc:
    case Op::Round:  // piecewise constant
    case Op::Lt:
    case Op::Le:
    case Op::Gt:
    case Op::Ge:
    case Op::EqEps:
    case Op::NeEps:
    case Op::And:
    case Op::Or:
    case Op::Not: break;  // derivative 0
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
    case Op::EndLoop: unexpectedOp(op, "dualOp");  // not reached: hfPureOp has thrown already
  }
  return r;
}

}  // namespace hfc
