// Op coverage: every op of ops.def has a program here, and each evaluator (point, interval,
// gradient) handles it: the point value equals an independent formula, the interval over a
// tiny box around the point is narrow and contains it, the gradient's value equals the point
// value and its derivatives match central differences. An op added to ops.def without an
// entry here fails the test.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>

#include "hfc/eval/evaluators.h"
#include "hfc/eval/hf_math.h"
#include "hfc/eval/interval_math.h"
#include "ir_fixtures.h"

namespace hfc {
namespace {

using test::ModelBuilder;
using F3 = std::function<double(double, double, double)>;

const std::map<Op, F3>& pureFormulas() {
  static const std::map<Op, F3> m = {
      {Op::Neg, [](double a, double, double) { return -a; }},
      {Op::Add, [](double a, double b, double) { return a + b; }},
      {Op::Sub, [](double a, double b, double) { return a - b; }},
      {Op::Mul, [](double a, double b, double) { return a * b; }},
      {Op::Div, [](double a, double b, double) { return a / b; }},
      {Op::Pow, [](double a, double b, double) { return std::pow(a, b); }},
      {Op::Square, [](double a, double, double) { return a * a; }},
      {Op::Sqrt, [](double a, double, double) { return std::sqrt(a); }},
      {Op::Exp, [](double a, double, double) { return std::exp(a); }},
      {Op::Log, [](double a, double, double) { return std::log(a); }},
      {Op::Log10, [](double a, double, double) { return std::log10(a); }},
      {Op::Sin, [](double a, double, double) { return std::sin(a); }},
      {Op::Cos, [](double a, double, double) { return std::cos(a); }},
      {Op::Tan, [](double a, double, double) { return std::tan(a); }},
      {Op::Asin, [](double a, double, double) { return std::asin(a); }},
      {Op::Acos, [](double a, double, double) { return std::acos(a); }},
      {Op::Atan, [](double a, double, double) { return std::atan(a); }},
      {Op::Atan2, [](double a, double b, double) { return std::atan2(a, b); }},
      {Op::Sinh, [](double a, double, double) { return std::sinh(a); }},
      {Op::Cosh, [](double a, double, double) { return std::cosh(a); }},
      {Op::Tanh, [](double a, double, double) { return std::tanh(a); }},
      {Op::Abs, [](double a, double, double) { return std::fabs(a); }},
      {Op::Min, [](double a, double b, double) { return std::min(a, b); }},
      {Op::Max, [](double a, double b, double) { return std::max(a, b); }},
      {Op::Floor, [](double a, double, double) { return std::floor(a); }},
      {Op::Ceil, [](double a, double, double) { return std::ceil(a); }},
      {Op::Trunc, [](double a, double, double) { return std::trunc(a); }},
      {Op::Frac, [](double a, double, double) { return a - std::trunc(a); }},
      {Op::Round, [](double a, double, double) { return std::floor(a + 0.5); }},
      {Op::Fmod, [](double a, double b, double) { return std::fmod(a, b); }},
      {Op::ROr, [](double a, double b, double) { return a + b + std::hypot(a, b); }},
      {Op::RAnd, [](double a, double b, double) { return a + b - std::hypot(a, b); }},
      {Op::RSub, [](double a, double b, double) { return a - b - std::hypot(a, b); }},
      {Op::Lt, [](double a, double b, double) { return a < b ? 1.0 : 0.0; }},
      {Op::Le, [](double a, double b, double) { return a <= b ? 1.0 : 0.0; }},
      {Op::Gt, [](double a, double b, double) { return a > b ? 1.0 : 0.0; }},
      {Op::Ge, [](double a, double b, double) { return a >= b ? 1.0 : 0.0; }},
      {Op::EqEps, [](double a, double b, double) { return std::fabs(a - b) < 1e-6 ? 1.0 : 0.0; }},
      {Op::NeEps, [](double a, double b, double) { return std::fabs(a - b) < 1e-6 ? 0.0 : 1.0; }},
      {Op::And, [](double a, double b, double) { return (a != 0 && b != 0) ? 1.0 : 0.0; }},
      {Op::Or, [](double a, double b, double) { return (a != 0 || b != 0) ? 1.0 : 0.0; }},
      {Op::Not, [](double a, double, double) { return a != 0 ? 0.0 : 1.0; }},
      {Op::Select, [](double a, double b, double c) { return a != 0 ? b : c; }},
      {Op::ZeroSetHint, [](double a, double, double) { return a; }},
  };
  return m;
}

// A program exercising each non-pure op (and the leaves), with its expected value.
struct Case {
  Program p;
  F3 expected;
};

Case structuralCase(Op op) {
  ModelBuilder m;
  switch (op) {
    case Op::Const:
      return {m.finish(m.b.constant(2.5)), [](double, double, double) { return 2.5; }};
    case Op::Input:
    case Op::LoadVar:
    case Op::StoreVar:
      return {m.finish(m.b.mul(m.x(0), m.x(2))), [](double a, double, double c) { return a * c; }};
    case Op::Param:
      return {m.finish(m.b.add(m.x(0), m.b.param(0))),
              [](double a, double, double) { return a + 4.0; }};
    case Op::LoadIdx:
    case Op::StoreIdx: {
      int v = m.b.newArray("v", 2);
      m.b.storeIndexed(v, 2, m.b.constant(1), m.x(1));
      m.b.storeIndexed(v, 2, m.b.constant(2), m.x(0));
      return {m.finish(m.b.loadIndexed(v, 2, m.b.add(m.x(2), m.b.constant(1.6)))),
              [](double a, double, double) { return a; }};
    }
    case Op::If:
    case Op::Else:
    case Op::EndIf: {
      int r = m.b.newSlot("r");
      m.b.beginIf(m.b.binary(Op::Lt, m.x(0), m.x(1)));
      m.b.store(r, m.b.sq(m.x(2)));
      m.b.beginElse();
      m.b.store(r, m.x(0));
      m.b.endIf();
      return {m.finish(m.b.load(r)), [](double, double, double c) { return c * c; }};
    }
    case Op::Loop:
    case Op::LoopTest:
    case Op::EndLoop: {
      int i = m.b.newSlot("i"), s = m.b.newSlot("s");
      m.b.store(i, m.b.constant(0));
      m.b.store(s, m.b.constant(0));
      m.b.beginLoop(10);
      m.b.loopTest(m.b.binary(Op::Lt, m.b.load(i), m.b.constant(3)));
      m.b.store(s, m.b.add(m.b.load(s), m.x(1)));
      m.b.store(i, m.b.add(m.b.load(i), m.b.constant(1)));
      m.b.endLoop();
      return {m.finish(m.b.load(s)), [](double, double b, double) { return 3 * b; }};
    }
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
    case Op::ZeroSetHint: return {};  // pure ops: pureFormulas()
  }
  return {};
}

TEST(OpCoverage, EveryOpIsHandledByEveryEvaluator) {
  const double x[3] = {0.3, 0.7, 0.2};
  std::vector<double> params = {4.0};
  for (int k = 0; k < opCount(); ++k) {
    Op op = static_cast<Op>(k);
    SCOPED_TRACE(opInfo(op).name);
    Case c;
    auto it = pureFormulas().find(op);
    if (it != pureFormulas().end()) {
      c = {test::opProgram(op), it->second};
    } else {
      c = structuralCase(op);
      ASSERT_TRUE(c.expected) << "op " << opInfo(op).name << " has no coverage case";
    }
    bool used = false;
    for (const Instr& in : c.p.code) used = used || in.op == op;
    ASSERT_TRUE(used);
    ASSERT_EQ(verifyProgram(c.p), "");
    std::vector<double> xv(x, x + 3);
    PointResult pr = PointEvaluator(c.p).eval(xv, params);
    ASSERT_EQ(pr.status, EvalStatus::Ok) << pr.error;
    EXPECT_NEAR(pr.value, c.expected(x[0], x[1], x[2]), 1e-15);

    Interval box[3];
    for (int i = 0; i < 3; ++i) box[i] = {x[i] - 1e-9, x[i] + 1e-9};
    Interval r = IntervalEvaluator(c.p).eval(box, params);
    EXPECT_TRUE(r.contains(pr.value)) << "[" << r.lo << ", " << r.hi << "]";
    EXPECT_LT(r.hi - r.lo, 1e-6) << "[" << r.lo << ", " << r.hi << "]";

    GradientEvaluator ge(c.p);
    GradientResult g = ge.eval(xv, params);
    ASSERT_EQ(g.status, EvalStatus::Ok);
    EXPECT_EQ(g.value, pr.value);
    for (int i = 0; i < 3; ++i) {
      double h = 1e-6;
      double xp[3] = {x[0], x[1], x[2]}, xm[3] = {x[0], x[1], x[2]};
      xp[i] += h;
      xm[i] -= h;
      double fd = (c.expected(xp[0], xp[1], xp[2]) - c.expected(xm[0], xm[1], xm[2])) / (2 * h);
      EXPECT_NEAR(g.grad[i], fd, 1e-6 * (1 + std::fabs(fd))) << "d/dx" << i + 1;
    }
  }
}

// An op that has no value semantics (a leaf, memory or control op) reaching the pure-op
// evaluators is a bug: it throws, naming the op, instead of yielding a value.
TEST(OpCoverage, NonArithmeticOpsAreRejectedByName) {
  for (int k = 0; k < opCount(); ++k) {
    Op op = static_cast<Op>(k);
    if (hfIsArithmetic(op)) continue;
    SCOPED_TRACE(opInfo(op).name);
    DomainErr err = DomainErr::None;
    try {
      hfPureOp(op, 1, 2, 3, err);
      ADD_FAILURE() << "hfPureOp returned";
    } catch (const std::logic_error& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + opInfo(op).name + "'"),
                std::string::npos)
          << e.what();
    }
    EXPECT_THROW(iv::pureOp(op, iv::point(1), iv::point(2), iv::point(3)), std::logic_error);
  }
}

}  // namespace
}  // namespace hfc
