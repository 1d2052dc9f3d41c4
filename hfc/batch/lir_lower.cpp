// Program -> Lir for the batch evaluator: parameters and constants become immediates, pure ops
// on immediates are folded (in double, hf_math.h semantics), slot loads are forwarded from the
// last store in the same basic block, constant exponents and divisors are specialised, and in
// Grad mode every value gets three forward-mode partials expressed as ordinary ops.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "hfc/batch/tape.h"
#include "hfc/eval/hf_math.h"

namespace hfc::batch {

void unexpectedLOp(LOp op, const char* where) {
  if (op < LOp::Copy) unexpectedOp(static_cast<Op>(op), where);
  throw std::logic_error(std::string(where) + ": unexpected Lir op " +
                         std::to_string(static_cast<int>(op)));
}

double foldOp(LOp op, double a, double b, double c) {
  DomainErr err = DomainErr::None;
  switch (op) {
    case LOp::Copy: return a;
    case LOp::Bcast: return a;
    case LOp::PowInt:
    case LOp::PowReal: return hfPow(a, b, err);
    case LOp::Pow: {
      double r = hfPow(a, b, err);
      return err == DomainErr::None ? r : std::numeric_limits<double>::quiet_NaN();
    }
    case LOp::Neg:
    case LOp::Add:
    case LOp::Sub:
    case LOp::Mul:
    case LOp::Div:
    case LOp::Square:
    case LOp::Sqrt:
    case LOp::Exp:
    case LOp::Log:
    case LOp::Log10:
    case LOp::Sin:
    case LOp::Cos:
    case LOp::Tan:
    case LOp::Asin:
    case LOp::Acos:
    case LOp::Atan:
    case LOp::Atan2:
    case LOp::Sinh:
    case LOp::Cosh:
    case LOp::Tanh:
    case LOp::Abs:
    case LOp::Min:
    case LOp::Max:
    case LOp::Floor:
    case LOp::Ceil:
    case LOp::Trunc:
    case LOp::Frac:
    case LOp::Round:
    case LOp::Fmod:
    case LOp::ROr:
    case LOp::RAnd:
    case LOp::RSub:
    case LOp::Lt:
    case LOp::Le:
    case LOp::Gt:
    case LOp::Ge:
    case LOp::EqEps:
    case LOp::NeEps:
    case LOp::And:
    case LOp::Or:
    case LOp::Not:
    case LOp::Select:
    case LOp::ZeroSetHint: return hfPureOp(static_cast<Op>(op), a, b, c, err);
    case LOp::Const:
    case LOp::Input:
    case LOp::Param:
    case LOp::LoadVar:
    case LOp::StoreVar:
    case LOp::LoadIdx:
    case LOp::StoreIdx:
    case LOp::If:
    case LOp::Else:
    case LOp::EndIf:
    case LOp::Loop:
    case LOp::LoopTest:
    case LOp::EndLoop:
    case LOp::Count: break;
  }
  unexpectedLOp(op, "foldOp");  // not a pure op
}

namespace {

bool commutative(LOp op) {
  switch (op) {
    case LOp::Add:
    case LOp::Mul:
    case LOp::Min:
    case LOp::Max:
    case LOp::ROr:
    case LOp::RAnd:
    case LOp::EqEps:
    case LOp::NeEps:
    case LOp::And:
    case LOp::Or: return true;
    case LOp::Const:
    case LOp::Input:
    case LOp::Param:
    case LOp::LoadVar:
    case LOp::StoreVar:
    case LOp::LoadIdx:
    case LOp::StoreIdx:
    case LOp::Neg:
    case LOp::Sub:
    case LOp::Div:
    case LOp::Pow:
    case LOp::Square:
    case LOp::Sqrt:
    case LOp::Exp:
    case LOp::Log:
    case LOp::Log10:
    case LOp::Sin:
    case LOp::Cos:
    case LOp::Tan:
    case LOp::Asin:
    case LOp::Acos:
    case LOp::Atan:
    case LOp::Atan2:
    case LOp::Sinh:
    case LOp::Cosh:
    case LOp::Tanh:
    case LOp::Abs:
    case LOp::Floor:
    case LOp::Ceil:
    case LOp::Trunc:
    case LOp::Frac:
    case LOp::Round:
    case LOp::Fmod:
    case LOp::RSub:
    case LOp::Lt:
    case LOp::Le:
    case LOp::Gt:
    case LOp::Ge:
    case LOp::Not:
    case LOp::Select:
    case LOp::ZeroSetHint:
    case LOp::If:
    case LOp::Else:
    case LOp::EndIf:
    case LOp::Loop:
    case LOp::LoopTest:
    case LOp::EndLoop:
    case LOp::Copy:
    case LOp::Bcast:
    case LOp::PowInt:
    case LOp::PowReal:
    case LOp::Count: return false;
  }
  return false;
}

class Lowerer {
 public:
  Lowerer(const Program& p, const std::vector<double>& params, LirMode mode)
      : p_(p), params_(params), mode_(mode), S_(p.slotCount()) {
    lir_.slotCount = mode == LirMode::Grad ? 4 * S_ : S_;
    known_.assign(lir_.slotCount, Opnd{});
    hasKnown_.assign(lir_.slotCount, 0);
  }

  Lir run();

 private:
  Opnd emit(LOp op, Opnd a = {}, Opnd b = {}, Opnd c = {}, int ia = 0, int ib = 0);
  Opnd arith(LOp op, Opnd a, Opnd b, Opnd c);
  Opnd reg(Opnd o) { return o.isImm() ? emit(LOp::Bcast, o) : o; }
  int dslot(int s, int k) const { return (k + 1) * S_ + s; }
  void clearKnown() {
    for (int s : knownList_) hasKnown_[s] = 0;
    knownList_.clear();
  }
  void setKnown(int s, Opnd v) {
    if (!hasKnown_[s]) knownList_.push_back(s);
    hasKnown_[s] = 1;
    known_[s] = v;
  }
  Opnd load(int s) {
    if (hasKnown_[s]) return known_[s];
    Opnd v = emit(LOp::LoadVar, {}, {}, {}, s);
    setKnown(s, v);
    return v;
  }
  void store(int s, Opnd v) {
    emit(LOp::StoreVar, v, {}, {}, s);
    setKnown(s, v);
  }
  // Derivative arithmetic with the zero/one simplifications that keep gradient tapes short.
  static bool zero(Opnd o) { return o.isImm() && o.imm == 0.0; }
  static bool one(Opnd o) { return o.isImm() && o.imm == 1.0; }
  Opnd gAdd(Opnd x, Opnd y) { return zero(x) ? y : zero(y) ? x : arith(LOp::Add, x, y, {}); }
  Opnd gSub(Opnd x, Opnd y) {
    return zero(y) ? x : zero(x) ? arith(LOp::Neg, y, {}, {}) : arith(LOp::Sub, x, y, {});
  }
  Opnd gMul(Opnd x, Opnd y) {
    if (zero(x) || zero(y)) return Opnd::constant(0);
    if (one(x)) return y;
    if (one(y)) return x;
    return arith(LOp::Mul, x, y, {});
  }
  Opnd gNeg(Opnd x) { return zero(x) ? x : arith(LOp::Neg, x, {}, {}); }
  void gradOf(const Instr& in, int i);

  const Program& p_;
  const std::vector<double>& params_;
  LirMode mode_;
  int S_;
  Lir lir_;
  std::vector<Opnd> val_;
  std::vector<Opnd> grad_;  // 3 per IR value
  std::vector<Opnd> known_;
  std::vector<char> hasKnown_;
  std::vector<int> knownList_;
  Opnd inputs_[3];
};

Opnd Lowerer::emit(LOp op, Opnd a, Opnd b, Opnd c, int ia, int ib) {
  LInstr in;
  in.op = op;
  in.a = a;
  in.b = b;
  in.c = c;
  in.ia = ia;
  in.ib = ib;
  lir_.code.push_back(in);
  return Opnd::value(static_cast<int32_t>(lir_.code.size() - 1));
}

// A pure op with folding and operand specialisation.
Opnd Lowerer::arith(LOp op, Opnd a, Opnd b, Opnd c) {
  int ar = op < LOp::Copy ? opInfo(static_cast<Op>(op)).arity : 1;
  bool allImm = a.isImm() && (ar < 2 || b.isImm()) && (ar < 3 || c.isImm());
  if (allImm) return Opnd::constant(foldOp(op, a.imm, b.imm, c.imm));
  switch (op) {
    case LOp::ZeroSetHint: return a;
    case LOp::Select:
      if (a.isImm()) return hfTruth(a.imm) ? b : c;
      if (!b.isImm() && !c.isImm() && b.v == c.v) return b;
      return emit(op, a, b, c);
    case LOp::Div:
      if (b.isImm() && std::fabs(b.imm) >= kEps)
        return emit(LOp::Mul, a, Opnd::constant(1.0 / b.imm));
      break;
    case LOp::Pow:
      if (b.isImm()) {
        if (hfPowIsIntegral(b.imm)) {
          double n = hfRound(std::fabs(b.imm));
          if (n > 1 << 30) n = 1 << 30;
          int flags = (b.imm < 0 ? 1 : 0) | (b.imm <= kEps ? 2 : 0);
          return emit(LOp::PowInt, a, b, {}, static_cast<int>(n), flags);
        }
        return emit(LOp::PowReal, a, b);
      }
      break;
    case LOp::Lt:
    case LOp::Le:
    case LOp::Gt:
    case LOp::Ge:
      if (a.isImm()) {  // mirror so the immediate is the second operand
        LOp m = op == LOp::Lt   ? LOp::Gt
                : op == LOp::Le ? LOp::Ge
                : op == LOp::Gt ? LOp::Lt
                                : LOp::Le;
        return emit(m, b, a);
      }
      break;
    case LOp::Neg:
    case LOp::Add:
    case LOp::Sub:
    case LOp::Mul:
    case LOp::Square:
    case LOp::Sqrt:
    case LOp::Exp:
    case LOp::Log:
    case LOp::Log10:
    case LOp::Sin:
    case LOp::Cos:
    case LOp::Tan:
    case LOp::Asin:
    case LOp::Acos:
    case LOp::Atan:
    case LOp::Atan2:
    case LOp::Sinh:
    case LOp::Cosh:
    case LOp::Tanh:
    case LOp::Abs:
    case LOp::Min:
    case LOp::Max:
    case LOp::Floor:
    case LOp::Ceil:
    case LOp::Trunc:
    case LOp::Frac:
    case LOp::Round:
    case LOp::Fmod:
    case LOp::ROr:
    case LOp::RAnd:
    case LOp::RSub:
    case LOp::EqEps:
    case LOp::NeEps:
    case LOp::And:
    case LOp::Or:
    case LOp::Not:
    case LOp::Copy:
    case LOp::Bcast:
    case LOp::PowInt:
    case LOp::PowReal:
      if (commutative(op) && a.isImm()) return emit(op, b, a);
      break;
    case LOp::Const:
    case LOp::Input:
    case LOp::Param:
    case LOp::LoadVar:
    case LOp::StoreVar:
    case LOp::LoadIdx:
    case LOp::StoreIdx:
    case LOp::If:
    case LOp::Else:
    case LOp::EndIf:
    case LOp::Loop:
    case LOp::LoopTest:
    case LOp::EndLoop:
    case LOp::Count: unexpectedLOp(op, "arith");  // not a pure op
  }
  return emit(op, a, b, c);
}

Lir Lowerer::run() {
  const size_t n = p_.code.size();
  val_.assign(n, Opnd{});
  if (mode_ == LirMode::Grad) grad_.assign(3 * n, Opnd::constant(0));
  // Coordinates first, so every region sees them.
  bool used[3] = {false, false, false};
  for (const Instr& in : p_.code)
    if (in.op == Op::Input && in.ia >= 0 && in.ia < 3) used[in.ia] = true;
  for (int k = 0; k < 3; ++k)
    inputs_[k] = used[k] ? emit(LOp::Input, {}, {}, {}, k) : Opnd::constant(0);

  for (size_t i = 0; i < n; ++i) {
    const Instr& in = p_.code[i];
    const bool g = mode_ == LirMode::Grad;
    auto V = [&](ValueId id) { return val_[id]; };
    switch (in.op) {
      case Op::Const: val_[i] = Opnd::constant(in.imm); break;
      case Op::Input:
        val_[i] = in.ia >= 0 && in.ia < 3 ? inputs_[in.ia] : Opnd::constant(0);
        if (g && in.ia >= 0 && in.ia < 3) grad_[3 * i + in.ia] = Opnd::constant(1);
        break;
      case Op::Param:
        val_[i] = Opnd::constant(
            in.ia >= 0 && static_cast<size_t>(in.ia) < params_.size() ? params_[in.ia] : 0.0);
        break;
      case Op::LoadVar:
        val_[i] = load(in.ia);
        if (g)
          for (int k = 0; k < 3; ++k) grad_[3 * i + k] = load(dslot(in.ia, k));
        break;
      case Op::StoreVar:
        store(in.ia, V(in.a));
        if (g)
          for (int k = 0; k < 3; ++k) store(dslot(in.ia, k), grad_[3 * in.a + k]);
        break;
      case Op::LoadIdx: {
        Opnd idx = V(in.a);
        if (idx.isImm()) {
          double e = hfRound(idx.imm);
          if (e >= 1 && e <= in.ib) {
            int s = in.ia + static_cast<int>(e) - 1;
            val_[i] = load(s);
            if (g)
              for (int k = 0; k < 3; ++k) grad_[3 * i + k] = load(dslot(s, k));
          } else {
            val_[i] = Opnd::constant(std::numeric_limits<double>::quiet_NaN());
          }
          break;
        }
        val_[i] = emit(LOp::LoadIdx, idx, {}, {}, in.ia, in.ib);
        if (g)
          for (int k = 0; k < 3; ++k)
            grad_[3 * i + k] = emit(LOp::LoadIdx, idx, {}, {}, dslot(in.ia, k), in.ib);
        break;
      }
      case Op::StoreIdx: {
        Opnd idx = V(in.a);
        if (idx.isImm()) {
          double e = hfRound(idx.imm);
          if (e >= 1 && e <= in.ib) {
            int s = in.ia + static_cast<int>(e) - 1;
            store(s, V(in.b));
            if (g)
              for (int k = 0; k < 3; ++k) store(dslot(s, k), grad_[3 * in.b + k]);
          }
          break;
        }
        emit(LOp::StoreIdx, idx, V(in.b), {}, in.ia, in.ib);
        if (g)
          for (int k = 0; k < 3; ++k)
            emit(LOp::StoreIdx, idx, grad_[3 * in.b + k], {}, dslot(in.ia, k), in.ib);
        clearKnown();  // conservative: any element of the array may have changed
        break;
      }
      case Op::If: {
        Opnd c = reg(V(in.a));
        clearKnown();
        emit(LOp::If, c);
        break;
      }
      case Op::Else:
        clearKnown();
        emit(LOp::Else);
        break;
      case Op::EndIf:
        clearKnown();
        emit(LOp::EndIf);
        break;
      case Op::Loop: {
        clearKnown();
        int cap = loopIterationLimit(in, in.ia > 0 ? in.ia : p_.loopCap);
        emit(LOp::Loop, {}, {}, {}, cap);
        break;
      }
      case Op::LoopTest: {
        Opnd c = reg(V(in.a));
        clearKnown();
        emit(LOp::LoopTest, c);
        break;
      }
      case Op::EndLoop:
        clearKnown();
        emit(LOp::EndLoop);
        break;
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
        int ar = opInfo(in.op).arity;
        Opnd a = ar > 0 ? V(in.a) : Opnd{}, b = ar > 1 ? V(in.b) : Opnd{},
             c = ar > 2 ? V(in.c) : Opnd{};
        val_[i] = arith(lopOf(in.op), a, b, c);
        // Division by |b| < EPS has no value (NaN), as the point evaluator and the GLSL's
        // hf_div; a constant divisor is checked here once.
        if (in.op == Op::Div && !(b.isImm() && std::fabs(b.imm) >= kEps))
          val_[i] = arith(LOp::Select,
                          arith(LOp::Ge, arith(LOp::Abs, b, {}, {}), Opnd::constant(kEps), {}),
                          val_[i], Opnd::constant(std::numeric_limits<double>::quiet_NaN()));
        if (g) gradOf(in, static_cast<int>(i));
        break;
      }
    }
  }
  auto outOf = [&](ValueId id) { return id >= 0 ? val_[id] : Opnd::constant(0); };
  lir_.outputs.push_back(LOutput{outOf(p_.result), -1});
  if (mode_ == LirMode::Attrs)
    for (int s : p_.attrSlots) lir_.outputs.push_back(LOutput{{}, s});
  if (mode_ == LirMode::Grad)
    for (int k = 0; k < 3; ++k)
      lir_.outputs.push_back(
          LOutput{p_.result >= 0 ? grad_[3 * p_.result + k] : Opnd::constant(0), -1});
  return std::move(lir_);
}

// Forward-mode rule of one pure op: grad_[3i+k] from the operands' partials.
void Lowerer::gradOf(const Instr& in, int i) {
  auto C = [](double x) { return Opnd::constant(x); };
  const Opnd A = in.a >= 0 ? val_[in.a] : Opnd{}, B = in.b >= 0 ? val_[in.b] : Opnd{};
  const Opnd R = val_[i];
  const Opnd* dA = in.a >= 0 ? &grad_[3 * in.a] : nullptr;
  const Opnd* dB = in.b >= 0 ? &grad_[3 * in.b] : nullptr;
  Opnd* d = &grad_[3 * i];
  auto anyNonZero = [&](const Opnd* x) { return x && (!zero(x[0]) || !zero(x[1]) || !zero(x[2])); };
  if (!anyNonZero(dA) && !anyNonZero(dB) && !(in.op == Op::Select && in.c >= 0)) return;
  auto chain = [&](Opnd t) {  // d = t * dA
    for (int k = 0; k < 3; ++k) d[k] = gMul(t, dA[k]);
  };
  auto chain2 = [&](Opnd ta, Opnd tb) {  // d = ta * dA + tb * dB
    for (int k = 0; k < 3; ++k) d[k] = gAdd(gMul(ta, dA[k]), gMul(tb, dB[k]));
  };
  auto ar = [&](LOp op, Opnd x, Opnd y = {}, Opnd z = {}) { return arith(op, x, y, z); };
  switch (in.op) {
    case Op::Neg:
      for (int k = 0; k < 3; ++k) d[k] = gNeg(dA[k]);
      break;
    case Op::Add:
      for (int k = 0; k < 3; ++k) d[k] = gAdd(dA[k], dB[k]);
      break;
    case Op::Sub:
      for (int k = 0; k < 3; ++k) d[k] = gSub(dA[k], dB[k]);
      break;
    case Op::Mul: chain2(B, A); break;
    case Op::Div: {
      Opnd inv = ar(LOp::Div, C(1), B);
      chain2(inv, ar(LOp::Neg, ar(LOp::Mul, R, inv)));
      break;
    }
    case Op::Pow: {
      Opnd ta;
      if (B.isImm() && hfPowIsIntegral(B.imm)) {
        double n = hfRound(std::fabs(B.imm)) * (B.imm < 0 ? -1 : 1);
        ta = n == 0 ? C(0) : ar(LOp::Mul, C(n), ar(LOp::Pow, A, C(n - 1)));
      } else {
        ta = ar(LOp::Mul, B, ar(LOp::Pow, A, ar(LOp::Sub, B, C(1))));
      }
      Opnd tb = anyNonZero(dB) ? ar(LOp::Mul, R, ar(LOp::Log, A)) : C(0);
      chain2(ta, tb);
      break;
    }
    case Op::Square: chain(ar(LOp::Mul, C(2), A)); break;
    case Op::Sqrt:  // 0 at 0, as the GradientEvaluator
      chain(ar(LOp::Select, ar(LOp::Gt, R, C(0)), ar(LOp::Div, C(0.5), R), C(0)));
      break;
    case Op::Exp: chain(R); break;
    case Op::Log: chain(ar(LOp::Div, C(1), A)); break;
    case Op::Log10: chain(ar(LOp::Div, C(1 / std::log(10.0)), A)); break;
    case Op::Sin: chain(ar(LOp::Cos, A)); break;
    case Op::Cos: chain(ar(LOp::Neg, ar(LOp::Sin, A))); break;
    case Op::Tan: chain(ar(LOp::Add, C(1), ar(LOp::Square, R))); break;
    case Op::Asin:
    case Op::Acos: {
      Opnd q = ar(LOp::Sub, C(1), ar(LOp::Square, A));
      Opnd t = ar(LOp::Div, C(in.op == Op::Asin ? 1 : -1), ar(LOp::Sqrt, q));
      chain(ar(LOp::Select, ar(LOp::Gt, q, C(0)), t, C(0)));
      break;
    }
    case Op::Atan: chain(ar(LOp::Div, C(1), ar(LOp::Add, C(1), ar(LOp::Square, A)))); break;
    case Op::Atan2: {
      Opnd inv = ar(LOp::Div, C(1), ar(LOp::Add, ar(LOp::Square, A), ar(LOp::Square, B)));
      chain2(ar(LOp::Mul, B, inv), ar(LOp::Neg, ar(LOp::Mul, A, inv)));
      break;
    }
    case Op::Sinh: chain(ar(LOp::Cosh, A)); break;
    case Op::Cosh: chain(ar(LOp::Sinh, A)); break;
    case Op::Tanh: chain(ar(LOp::Sub, C(1), ar(LOp::Square, R))); break;
    case Op::Abs: chain(ar(LOp::Select, ar(LOp::Lt, A, C(0)), C(-1), C(1))); break;
    case Op::Min:
    case Op::Max: {
      Opnd sel = ar(in.op == Op::Min ? LOp::Lt : LOp::Gt, A, B);  // matches (a<b)?a:b
      for (int k = 0; k < 3; ++k)
        d[k] = zero(dA[k]) && zero(dB[k]) ? C(0) : ar(LOp::Select, sel, dA[k], dB[k]);
      break;
    }
    case Op::Frac:
      for (int k = 0; k < 3; ++k) d[k] = dA[k];
      break;
    case Op::Fmod: chain2(C(1), ar(LOp::Neg, ar(LOp::Trunc, ar(LOp::Div, A, B)))); break;
    case Op::ROr:
    case Op::RAnd:
    case Op::RSub: {
      Opnd r = ar(LOp::Sqrt, ar(LOp::Add, ar(LOp::Square, A), ar(LOp::Square, B)));
      Opnd inv = ar(LOp::Div, C(1), ar(LOp::Max, r, C(1e-30)));
      double s = in.op == Op::ROr ? 1 : -1;
      Opnd ta = ar(LOp::Add, C(1), ar(LOp::Mul, C(s), ar(LOp::Mul, A, inv)));
      Opnd tb =
          ar(LOp::Add, C(in.op == Op::RSub ? -1 : 1), ar(LOp::Mul, C(s), ar(LOp::Mul, B, inv)));
      chain2(ta, tb);
      break;
    }
    case Op::Select: {
      const Opnd* dC = &grad_[3 * in.c];
      for (int k = 0; k < 3; ++k)
        d[k] = zero(dB[k]) && zero(dC[k]) ? C(0) : ar(LOp::Select, A, dB[k], dC[k]);
      break;
    }
    case Op::ZeroSetHint:
      for (int k = 0; k < 3; ++k) d[k] = dA[k];
      break;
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
    case Op::EndLoop: unexpectedOp(in.op, "gradOf");  // run() lowers these itself
  }
}

}  // namespace

Lir lowerToLir(const Program& p, const std::vector<double>& params, LirMode mode) {
  return Lowerer(p, params, mode).run();
}

}  // namespace hfc::batch
