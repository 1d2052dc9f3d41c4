// DoubleResampler: the model's value program in double, as a straight line of pure ops where
// it has no control flow, else on the strict point evaluator.
#include "hfc/methods/double_resample.h"

#include <algorithm>

#include "hfc/batch/batch_evaluator.h"
#include "hfc/eval/hf_math.h"
#include "hfc/eval/strict_interpreter.h"
#include "hfc/eval/value_program.h"

namespace hfc {

DoubleResampler::DoubleResampler(const Program& p)
    : point_(valueProgram(p)), grad_(valueProgram(p)), params_(std::max(p.aDim, 1), 0.0) {
  if (!buildStraight(valueProgram(p))) steps_.clear();
}

bool DoubleResampler::buildStraight(const Program& p) {
  const int n = static_cast<int>(p.code.size());
  std::vector<int> at(n, -1), slot(p.slotCount(), -1);  // value / slot -> its step
  auto constIndex = [&](ValueId v, int size) {
    if (v < 0 || v >= n || p.code[v].op != Op::Const) return -1;
    return strict::elementIndex(p.code[v].imm, size);
  };
  for (int i = 0; i < n; ++i) {
    const Instr& in = p.code[i];
    auto push = [&](Step s) {
      at[i] = static_cast<int>(steps_.size());
      steps_.push_back(s);
    };
    switch (in.op) {
      case Op::Const: push({in.op, 0, 0, 0, in.imm}); break;
      case Op::Input:
      case Op::Param: push({in.op, in.ia, 0, 0, 0}); break;
      case Op::LoadVar:
        if (slot[in.ia] < 0) return false;  // read before any store: the strict evaluator's
        at[i] = slot[in.ia];
        break;
      case Op::StoreVar: slot[in.ia] = at[in.a]; break;
      case Op::LoadIdx: {
        const int e = constIndex(in.a, in.ib);
        if (e < 0 || slot[in.ia + e] < 0) return false;
        at[i] = slot[in.ia + e];
        break;
      }
      case Op::StoreIdx: {
        const int e = constIndex(in.a, in.ib);
        if (e < 0) return false;
        slot[in.ia + e] = at[in.b];
        break;
      }
      case Op::If:
      case Op::Else:
      case Op::EndIf:
      case Op::Loop:
      case Op::LoopTest:
      case Op::EndLoop: return false;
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
        const int ar = in.op == Op::ZeroSetHint ? 1 : opInfo(in.op).arity;
        const int a = ar > 0 ? at[in.a] : 0, b = ar > 1 ? at[in.b] : 0, c = ar > 2 ? at[in.c] : 0;
        if (a < 0 || b < 0 || c < 0) return false;
        push({in.op, a, b, c, 0});
        break;
      }
    }
  }
  result_ = p.result >= 0 && p.result < n ? at[p.result] : -1;
  return result_ >= 0;
}

double DoubleResampler::value(const double x[3]) const {
  if (steps_.empty()) {
    double v = NAN;
    return point_.evalInto(std::span<const double>(x, 3), params_, v, {}) == EvalStatus::Ok ? v
                                                                                            : NAN;
  }
  thread_local std::vector<double> v;
  v.resize(steps_.size());
  DomainErr err = DomainErr::None;
  for (size_t i = 0; i < steps_.size(); ++i) {
    const Step& s = steps_[i];
    if (s.op == Op::Const)
      v[i] = s.imm;
    else if (s.op == Op::Input)
      v[i] = s.a >= 0 && s.a < 3 ? x[s.a] : 0.0;
    else if (s.op == Op::Param)
      v[i] = s.a >= 0 && static_cast<size_t>(s.a) < params_.size() ? params_[s.a] : 0.0;
    else
      v[i] = hfPureOp(s.op, v[s.a], v[s.b], v[s.c], err);  // every other step is a pure op
  }
  return err == DomainErr::None ? v[result_] : NAN;
}

void DoubleResampler::setParams(std::span<const double> params) {
  for (size_t i = 0; i < params_.size(); ++i) params_[i] = i < params.size() ? params[i] : 0.0;
}

float DoubleResampler::valueAt(float x, float y, float z) const {
  const double p[3] = {x, y, z};
  const double v = value(p);
  return v > 0 ? FLT_MAX : (v <= 0 ? -FLT_MAX : NAN);
}

void DoubleResampler::values(const double* x, const double* y, const double* z, int m,
                             double* out) const {
  const size_t ns = steps_.size();
  thread_local std::vector<double> buf;
  thread_local std::vector<uint8_t> bad;
  buf.resize(ns * m);
  bad.assign(m, 0);
  for (size_t i = 0; i < ns; ++i) {
    const Step& s = steps_[i];
    double* r = &buf[i * m];
    const double* A = &buf[static_cast<size_t>(s.a) * m];
    const double* B = &buf[static_cast<size_t>(s.b) * m];
    const double* C = &buf[static_cast<size_t>(s.c) * m];
    // the common ops as plain loops (vectorised); every other one through hfPureOp
    if (s.op == Op::Const) {
      std::fill(r, r + m, s.imm);
    } else if (s.op == Op::Input) {
      const double* in = s.a == 0 ? x : s.a == 1 ? y : s.a == 2 ? z : nullptr;
      for (int k = 0; k < m; ++k) r[k] = in ? in[k] : 0.0;
    } else if (s.op == Op::Param) {
      std::fill(r, r + m,
                s.a >= 0 && static_cast<size_t>(s.a) < params_.size() ? params_[s.a] : 0.0);
    } else if (s.op == Op::Add) {
      for (int k = 0; k < m; ++k) r[k] = A[k] + B[k];
    } else if (s.op == Op::Sub) {
      for (int k = 0; k < m; ++k) r[k] = A[k] - B[k];
    } else if (s.op == Op::Mul) {
      for (int k = 0; k < m; ++k) r[k] = A[k] * B[k];
    } else if (s.op == Op::Square) {
      for (int k = 0; k < m; ++k) r[k] = A[k] * A[k];
    } else if (s.op == Op::Neg) {
      for (int k = 0; k < m; ++k) r[k] = -A[k];
    } else if (s.op == Op::ROr) {
      for (int k = 0; k < m; ++k) r[k] = hfROr(A[k], B[k]);
    } else if (s.op == Op::RAnd) {
      for (int k = 0; k < m; ++k) r[k] = hfRAnd(A[k], B[k]);
    } else if (s.op == Op::RSub) {
      for (int k = 0; k < m; ++k) r[k] = hfRSub(A[k], B[k]);
    } else {
      for (int k = 0; k < m; ++k) {
        DomainErr err = DomainErr::None;
        r[k] = hfPureOp(s.op, A[k], B[k], C[k], err);
        bad[k] |= err != DomainErr::None;
      }
    }
  }
  const double* res = &buf[static_cast<size_t>(result_) * m];
  for (int k = 0; k < m; ++k) out[k] = bad[k] ? NAN : res[k];
}

void DoubleResampler::resample(const float* x, const float* y, const float* z, float* f,
                               int n) const {
  if (steps_.empty()) {
    for (int j = 0; j < n; ++j)
      if (!std::isfinite(f[j]) && !isLoopCapNaN(f[j])) f[j] = valueAt(x[j], y[j], z[j]);
    return;
  }
  constexpr int kBlock = 256;
  int idx[kBlock];
  double px[kBlock], py[kBlock], pz[kBlock], v[kBlock];
  for (int j0 = 0; j0 < n;) {
    int m = 0;
    for (; j0 < n && m < kBlock; ++j0)
      if (!std::isfinite(f[j0]) && !isLoopCapNaN(f[j0]))
        idx[m] = j0, px[m] = x[j0], py[m] = y[j0], pz[m] = z[j0], ++m;
    if (m == 0) continue;
    values(px, py, pz, m, v);
    for (int k = 0; k < m; ++k) f[idx[k]] = v[k] > 0 ? FLT_MAX : (v[k] <= 0 ? -FLT_MAX : NAN);
  }
}

bool DoubleResampler::normalAt(float x, float y, float z, float n[3]) const {
  const double p[3] = {x, y, z};
  const GradientResult r = grad_.eval(p, params_);
  if (r.status != EvalStatus::Ok) return false;
  const double l = std::sqrt(r.grad[0] * r.grad[0] + r.grad[1] * r.grad[1] + r.grad[2] * r.grad[2]);
  if (!(l > 0) || !std::isfinite(l)) return false;
  for (int k = 0; k < 3; ++k) n[k] = static_cast<float>(-r.grad[k] / l);
  return true;
}

}  // namespace hfc
