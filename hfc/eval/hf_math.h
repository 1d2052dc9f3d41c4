// Scalar HyperFun semantics in double, shared by the point evaluator, the gradient evaluator
// and the constant folder: HF_round, truth, '^' and the strict domain checks of every op.
// Each checked op returns a DomainErr code (None when the value is defined).
#pragma once

#include <cmath>

#include "hfc/ir/ir.h"

namespace hfc {

enum class DomainErr : unsigned char {
  None,
  DivZero,     // "Division by zero"
  NegPower,    // "Negative value for power"
  ZeroPower,   // "Zero value in negative or zero power"
  NegSqrt,     // "Negative value for square root"
  NegLog,      // "Negative for log function"
  ArcRange,    // "Argument must be in range -1.0 .. +1.0"
  Tan,         // "Cannot compute tan for this argument"
  IndexRange,  // "Array index out of range"
  Uninit,      // "Not initialized variable"
};

// The reference's wording of each run-time error.
inline const char* domainErrText(DomainErr e) {
  switch (e) {
    case DomainErr::None: return "no error";
    case DomainErr::DivZero: return "Division by zero";
    case DomainErr::NegPower: return "Negative value for power";
    case DomainErr::ZeroPower: return "Zero value in negative or zero power";
    case DomainErr::NegSqrt: return "Negative value for square root";
    case DomainErr::NegLog: return "Negative for log function";
    case DomainErr::ArcRange: return "Argument must be in range -1.0 .. +1.0";
    case DomainErr::Tan: return "Cannot compute tan for this argument";
    case DomainErr::IndexRange: return "Array index out of range";
    case DomainErr::Uninit: return "Not initialized variable";
  }
  return "error";
}

// HF_round: round half up (ceil, then minus one when more than .5 above).
inline double hfRound(double d) {
  double r = std::ceil(d);
  if (r - d > 0.5) r -= 1.0;
  return r;
}

inline bool hfTruth(double v) { return std::fabs(v) >= kEps; }

// Exponents above this many repeated multiplications use std::pow (the value has long
// saturated to 0, +-1 or +-inf, or differs from the reference in the last bits only).
constexpr double kPowLoopMax = 4096.0;

// HyperFun '^' exactly (int_calc.c). Sets err on the two '^' run-time errors.
inline double hfPow(double f1, double f2, DomainErr& err) {
  if (std::fabs(f1) < kEps) {
    if (f2 <= kEps) {
      err = DomainErr::ZeroPower;
      return 0.0;
    }
    return 0.0;
  }
  if (f2 - std::floor(f2) < kEps) {
    double n = hfRound(std::fabs(f2));
    double v = 1.0;
    if (n <= kPowLoopMax) {
      for (int i = 0, k = static_cast<int>(n); i < k; ++i) v *= f1;
    } else {
      v = std::pow(f1, n);
    }
    return f2 < 0 ? 1.0 / v : v;
  }
  if (f1 < 0) {
    err = DomainErr::NegPower;
    return 0.0;
  }
  return std::exp(f2 * std::log(f1));
}

// True when '^' takes the repeated-multiplication branch for exponent f2.
inline bool hfPowIsIntegral(double f2) { return f2 - std::floor(f2) < kEps; }

// R-functions without cancellation, as the float paths (hfc/batch/run_kernels.h): where the
// sum and the root nearly cancel, the same value as -2ab/(root - (a+b)) (union) or
// 2ab/(root + (a+b)) (intersection; difference with -b). So the sign is exact: a union is
// > 0 exactly where an argument is, and 0 with a 0 argument and a negative one stays <= 0
// (docs/ray_methods.md: a zero touched without a sign change is no surface).
inline double hfROr(double a, double b) {
  const double s = a + b, r = std::sqrt(a * a + b * b);
  return s >= 0 ? s + r : (-2 * a * b) / (r - s);
}
inline double hfRAnd(double a, double b) {
  const double s = a + b, r = std::sqrt(a * a + b * b);
  return s <= 0 ? s - r : (2 * a * b) / (r + s);
}
inline double hfRSub(double a, double b) { return hfRAnd(a, -b); }

inline double hfTrunc(double a) {
  double ip;
  std::modf(a, &ip);
  return ip;
}
inline double hfFrac(double a) {
  double ip;
  return std::modf(a, &ip);
}

// Every pure op on doubles with the strict checks. Returns the value; sets err on a domain
// error (the value is then meaningless). Leaves, memory and control ops never reach it.
inline double hfPureOp(Op op, double a, double b, double c, DomainErr& err) {
  switch (op) {
    case Op::Neg: return -a;
    case Op::Add: return a + b;
    case Op::Sub: return a - b;
    case Op::Mul: return a * b;
    case Op::Div:
      if (!(std::fabs(b) >= kEps)) err = DomainErr::DivZero;
      return a / b;
    case Op::Pow: return hfPow(a, b, err);
    case Op::Square: return a * a;
    case Op::Sqrt:
      if (a < 0) err = DomainErr::NegSqrt;
      return std::sqrt(a);
    case Op::Exp: return std::exp(a);
    case Op::Log:
      if (!(a > 0)) err = DomainErr::NegLog;
      return std::log(a);
    case Op::Log10:
      if (!(a > 0)) err = DomainErr::NegLog;
      return std::log10(a);
    case Op::Sin: return std::sin(a);
    case Op::Cos: return std::cos(a);
    case Op::Tan:
      if (std::fabs(std::cos(a)) < kEps) err = DomainErr::Tan;
      return std::tan(a);
    case Op::Asin:
      if (std::fabs(a) > 1) err = DomainErr::ArcRange;
      return std::asin(a);
    case Op::Acos:
      if (std::fabs(a) > 1) err = DomainErr::ArcRange;
      return std::acos(a);
    case Op::Atan: return std::atan(a);
    case Op::Atan2: return std::atan2(a, b);
    case Op::Sinh: return std::sinh(a);
    case Op::Cosh: return std::cosh(a);
    case Op::Tanh: return std::tanh(a);
    case Op::Abs: return std::fabs(a);
    case Op::Min: return a < b ? a : b;  // C: (a<b)?a:b in the reference's hfmin
    case Op::Max: return a > b ? a : b;
    case Op::Floor: return std::floor(a);
    case Op::Ceil: return std::ceil(a);
    case Op::Trunc: return hfTrunc(a);
    case Op::Frac: return hfFrac(a);
    case Op::Round: return hfRound(a);
    case Op::Fmod: return std::fmod(a, b);
    case Op::ROr: return hfROr(a, b);
    case Op::RAnd: return hfRAnd(a, b);
    case Op::RSub: return hfRSub(a, b);
    case Op::Lt: return a < b ? 1.0 : 0.0;
    case Op::Le: return a <= b ? 1.0 : 0.0;
    case Op::Gt: return a > b ? 1.0 : 0.0;
    case Op::Ge: return a >= b ? 1.0 : 0.0;
    case Op::EqEps: return std::fabs(a - b) < kEps ? 1.0 : 0.0;
    case Op::NeEps: return std::fabs(a - b) >= kEps ? 1.0 : 0.0;
    case Op::And: return hfTruth(a) && hfTruth(b) ? 1.0 : 0.0;
    case Op::Or: return hfTruth(a) || hfTruth(b) ? 1.0 : 0.0;
    case Op::Not: return hfTruth(a) ? 0.0 : 1.0;
    case Op::Select: return hfTruth(a) ? b : c;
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
    case Op::EndLoop: break;
  }
  unexpectedOp(op, "hfPureOp");  // not an arithmetic op
}

// True for the pure ops hfPureOp implements (every OpKind::Pure op except the leaves).
inline bool hfIsArithmetic(Op op) {
  return opInfo(op).kind == OpKind::Pure && op != Op::Const && op != Op::Input && op != Op::Param;
}

}  // namespace hfc
