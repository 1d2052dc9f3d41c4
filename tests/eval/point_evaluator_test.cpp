// PointEvaluator: exact HyperFun semantics of the ops, every strict run-time error with its
// source position, control flow, loop cap, uninitialised reads, indexing and attributes.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hfc/eval/evaluators.h"
#include "ir_fixtures.h"

namespace hfc {
namespace {

using test::constBinary;
using test::ModelBuilder;

PointResult run(const Program& p, std::vector<double> x = {0, 0, 0}, std::vector<double> a = {}) {
  EXPECT_EQ(verifyProgram(p), "");
  PointEvaluator ev(p);
  return ev.eval(x, a);
}

double value(const Program& p, std::vector<double> x = {0, 0, 0}) {
  PointResult r = run(p, x);
  EXPECT_EQ(r.status, EvalStatus::Ok) << r.error;
  return r.value;
}

void expectError(const Program& p, const std::string& text, std::vector<double> x = {0, 0, 0}) {
  PointResult r = run(p, x);
  EXPECT_EQ(r.status, EvalStatus::DomainError);
  EXPECT_NE(r.error.find(text), std::string::npos) << r.error;
  EXPECT_TRUE(std::isnan(r.value));
}

TEST(PointEval, PowQuirks) {
  EXPECT_EQ(value(constBinary(Op::Pow, 2, 3.0000001)), 8.0);
  EXPECT_EQ(value(constBinary(Op::Pow, -2, 3)), -8.0);
  EXPECT_EQ(value(constBinary(Op::Pow, -2, -2)), 0.25);
  EXPECT_EQ(value(constBinary(Op::Pow, 2, 2.9999999)), std::exp(2.9999999 * std::log(2.0)));
  EXPECT_NEAR(value(constBinary(Op::Pow, 2, 2.9999999)), 7.999999445482274, 1e-15);
  EXPECT_EQ(value(constBinary(Op::Pow, 0, 2)), 0.0);
  EXPECT_EQ(value(constBinary(Op::Pow, 5, 0)), 1.0);
  EXPECT_EQ(value(constBinary(Op::Pow, 1e-7, 0.5)), 0.0);  // |base| < EPS, positive exponent
  expectError(constBinary(Op::Pow, -8, 1.0 / 3.0), "Negative value for power");
  expectError(constBinary(Op::Pow, 0, -1), "Zero value in negative or zero power");
  expectError(constBinary(Op::Pow, 0, 0), "Zero value in negative or zero power");
  // 2^3^2 is left-associative in HyperFun; the IR just chains: (2^3)^2 = 64.
  Program p;
  Builder b(p);
  p.result = b.binary(Op::Pow, b.binary(Op::Pow, b.constant(2), b.constant(3)), b.constant(2));
  EXPECT_EQ(value(p), 64.0);
}

TEST(PointEval, DivisionByTinyDivisor) {
  expectError(constBinary(Op::Div, 1, 0), "Division by zero");
  expectError(constBinary(Op::Div, 1, 9e-7), "Division by zero");
  expectError(constBinary(Op::Div, 1, -9e-7), "Division by zero");
  EXPECT_EQ(value(constBinary(Op::Div, 1, 1e-6)), 1e6);
  EXPECT_EQ(value(constBinary(Op::Div, 3, 4)), 0.75);
}

TEST(PointEval, ErrorCarriesSourcePosition) {
  Program p;
  Builder b(p);
  b.setLoc({7, 14});
  p.result = b.binary(Op::Div, b.constant(1), b.constant(0));
  PointResult r = run(p);
  EXPECT_EQ(r.error, "7:14: Division by zero");
}

TEST(PointEval, UnaryDomainErrors) {
  auto unary = [](Op op, double a) {
    Program p;
    Builder b(p);
    p.result = b.unary(op, b.constant(a));
    return p;
  };
  expectError(unary(Op::Sqrt, -1e-300), "Negative value for square root");
  EXPECT_EQ(value(unary(Op::Sqrt, 0)), 0.0);
  expectError(unary(Op::Log, 0), "Negative for log function");
  expectError(unary(Op::Log, -1), "Negative for log function");
  expectError(unary(Op::Log10, 0), "Negative for log function");
  EXPECT_EQ(value(unary(Op::Log10, 1000)), 3.0);
  expectError(unary(Op::Asin, 1.0000001), "Argument must be in range");
  expectError(unary(Op::Acos, -1.5), "Argument must be in range");
  EXPECT_EQ(value(unary(Op::Asin, 1)), std::asin(1.0));
  expectError(unary(Op::Tan, M_PI / 2), "Cannot compute tan");
  EXPECT_EQ(value(unary(Op::Tan, 1)), std::tan(1.0));
}

TEST(PointEval, RoundingAndIntegerOps) {
  auto unary = [](Op op, double a) {
    Program p;
    Builder b(p);
    p.result = b.unary(op, b.constant(a));
    return p;
  };
  EXPECT_EQ(value(unary(Op::Round, 2.5)), 3.0);
  EXPECT_EQ(value(unary(Op::Round, -2.5)), -2.0);
  EXPECT_EQ(value(unary(Op::Round, 1.6)), 2.0);
  EXPECT_EQ(value(unary(Op::Round, -1.6)), -2.0);
  EXPECT_EQ(value(unary(Op::Trunc, -2.7)), -2.0);
  EXPECT_EQ(value(unary(Op::Frac, -2.75)), -0.75);
  EXPECT_EQ(value(unary(Op::Floor, -2.5)), -3.0);
  EXPECT_EQ(value(unary(Op::Ceil, -2.5)), -2.0);
  EXPECT_EQ(value(constBinary(Op::Fmod, -7, 3)), -1.0);
  EXPECT_TRUE(std::isnan(run(constBinary(Op::Fmod, 7, 0)).value));
  EXPECT_EQ(run(constBinary(Op::Fmod, 7, 0)).status, EvalStatus::Ok);  // mod(7,0) = NaN, no error
}

TEST(PointEval, RFunctionsAndConditions) {
  EXPECT_EQ(value(constBinary(Op::ROr, 3, 4)), 12.0);
  EXPECT_EQ(value(constBinary(Op::RAnd, 3, 4)), 2.0);
  EXPECT_EQ(value(constBinary(Op::RSub, 3, 4)), -6.0);
  EXPECT_EQ(value(constBinary(Op::EqEps, 1, 1 + 5e-7)), 1.0);
  EXPECT_EQ(value(constBinary(Op::EqEps, 1, 1 + 2e-6)), 0.0);
  EXPECT_EQ(value(constBinary(Op::NeEps, 1, 1 + 5e-7)), 0.0);
  EXPECT_EQ(value(constBinary(Op::And, 1e-6, 1)), 1.0);
  EXPECT_EQ(value(constBinary(Op::And, 9e-7, 1)), 0.0);
  EXPECT_EQ(value(constBinary(Op::Or, 9e-7, -1)), 1.0);
  EXPECT_EQ(value(constBinary(Op::Lt, 1, 1)), 0.0);
  EXPECT_EQ(value(constBinary(Op::Le, 1, 1)), 1.0);
  EXPECT_EQ(value(constBinary(Op::Min, 1, 2)), 1.0);
  EXPECT_EQ(value(constBinary(Op::Max, 1, 2)), 2.0);
  EXPECT_EQ(value(constBinary(Op::Atan2, 1, -1)), std::atan2(1.0, -1.0));
  EXPECT_EQ(value(constBinary(Op::ZeroSetHint, 5, 7)), 5.0);
}

TEST(PointEval, InputsParamsAndMissingCoordinates) {
  ModelBuilder m;
  ValueId r = m.b.add(m.b.mul(m.x(0), m.x(1)), m.b.add(m.x(2), m.b.param(0)));
  Program p = m.finish(r);
  PointEvaluator ev(p);
  std::vector<double> a = {10};
  std::vector<double> x = {2, 3, 4};
  EXPECT_EQ(ev.eval(x, a).value, 20.0);
  std::vector<double> x2 = {2, 3};  // missing coordinates read 0
  EXPECT_EQ(ev.eval(x2, a).value, 16.0);
  double v = 0;
  EXPECT_EQ(ev.evalInto(x, a, v, {}), EvalStatus::Ok);
  EXPECT_EQ(v, 20.0);
}

TEST(PointEval, UninitialisedReadOnUntakenBranch) {
  // if x1 > 0 then r = 1; endif; result = r
  ModelBuilder m;
  int r = m.b.newSlot("r");
  m.b.beginIf(m.b.binary(Op::Gt, m.x(0), m.b.constant(0)));
  m.b.store(r, m.b.constant(1));
  m.b.endIf();
  Program p = m.finish(m.b.load(r));
  PointEvaluator ev(p);
  std::vector<double> pos = {1, 0, 0}, neg = {-1, 0, 0};
  EXPECT_EQ(ev.eval(pos, {}).value, 1.0);
  PointResult bad = ev.eval(neg, {});
  EXPECT_EQ(bad.status, EvalStatus::DomainError);
  EXPECT_NE(bad.error.find("Not initialized variable"), std::string::npos);
  // Locals start uninitialised on every evaluation: the previous point's value does not leak.
  EXPECT_EQ(ev.eval(pos, {}).status, EvalStatus::Ok);
  EXPECT_EQ(ev.eval(neg, {}).status, EvalStatus::DomainError);
}

TEST(PointEval, IfElse) {
  ModelBuilder m;
  int r = m.b.newSlot("r");
  m.b.beginIf(m.b.binary(Op::Gt, m.x(0), m.b.constant(0)));
  m.b.store(r, m.b.constant(1));
  m.b.beginElse();
  m.b.store(r, m.b.constant(2));
  m.b.endIf();
  Program p = m.finish(m.b.load(r));
  EXPECT_EQ(value(p, {1, 0, 0}), 1.0);
  EXPECT_EQ(value(p, {-1, 0, 0}), 2.0);
  EXPECT_EQ(value(p, {5e-7, 0, 0}), 1.0);  // '>' is exact; only truth uses EPS
}

// while i < n loop s = s + i; i = i + 1; endloop   (n = x1)
Program sumLoop(int cap) {
  ModelBuilder m;
  int i = m.b.newSlot("i"), s = m.b.newSlot("s");
  m.b.store(i, m.b.constant(0));
  m.b.store(s, m.b.constant(0));
  m.b.beginLoop(cap);
  m.b.loopTest(m.b.binary(Op::Lt, m.b.load(i), m.x(0)));
  m.b.store(s, m.b.add(m.b.load(s), m.b.load(i)));
  m.b.store(i, m.b.add(m.b.load(i), m.b.constant(1)));
  m.b.endLoop();
  return m.finish(m.b.load(s));
}

TEST(PointEval, WhileLoop) {
  Program p = sumLoop(1000);
  EXPECT_EQ(value(p, {10, 0, 0}), 45.0);
  EXPECT_EQ(value(p, {0, 0, 0}), 0.0);
  EXPECT_EQ(value(p, {1000, 0, 0}), 999.0 * 1000 / 2);  // exactly the cap: fine
  PointResult r = run(p, {1001, 0, 0});
  EXPECT_EQ(r.status, EvalStatus::LoopCap);
  EXPECT_NE(r.error.find("cap"), std::string::npos);
}

TEST(PointEval, LoopCapFromProgramWhenZero) {
  Program p = sumLoop(0);
  p.loopCap = 5;
  EXPECT_EQ(value(p, {5, 0, 0}), 10.0);
  EXPECT_EQ(run(p, {6, 0, 0}).status, EvalStatus::LoopCap);
}

TEST(PointEval, NestedLoops) {
  // i = 0; t = 0; while i < x1: j = 0; while j < x2: t = t + 1; j++; i++
  ModelBuilder m;
  int i = m.b.newSlot("i"), j = m.b.newSlot("j"), t = m.b.newSlot("t");
  m.b.store(i, m.b.constant(0));
  m.b.store(t, m.b.constant(0));
  m.b.beginLoop(100);
  m.b.loopTest(m.b.binary(Op::Lt, m.b.load(i), m.x(0)));
  m.b.store(j, m.b.constant(0));
  m.b.beginLoop(10);  // inner cap applies per entry of the inner loop
  m.b.loopTest(m.b.binary(Op::Lt, m.b.load(j), m.x(1)));
  m.b.store(t, m.b.add(m.b.load(t), m.b.constant(1)));
  m.b.store(j, m.b.add(m.b.load(j), m.b.constant(1)));
  m.b.endLoop();
  m.b.store(i, m.b.add(m.b.load(i), m.b.constant(1)));
  m.b.endLoop();
  Program p = m.finish(m.b.load(t));
  EXPECT_EQ(value(p, {7, 10, 0}), 70.0);
  EXPECT_EQ(run(p, {7, 11, 0}).status, EvalStatus::LoopCap);
}

TEST(PointEval, ArraysIndexRoundingAndRange) {
  // array v[3]; v[1]=10; v[2]=20; v[3]=30; result = v[x1]
  ModelBuilder m;
  int v = m.b.newArray("v", 3);
  for (int k = 0; k < 3; ++k)
    m.b.storeIndexed(v, 3, m.b.constant(k + 1), m.b.constant(10 * (k + 1)));
  Program p = m.finish(m.b.loadIndexed(v, 3, m.x(0)));
  EXPECT_EQ(value(p, {1, 0, 0}), 10.0);
  EXPECT_EQ(value(p, {1.6, 0, 0}), 20.0);
  EXPECT_EQ(value(p, {2.5, 0, 0}), 30.0);  // round half up
  EXPECT_EQ(value(p, {0.5, 0, 0}), 10.0);
  expectError(p, "Array index out of range", {0.49, 0, 0});
  expectError(p, "Array index out of range", {3.5, 0, 0});
  expectError(p, "Array index out of range", {NAN, 0, 0});
  expectError(p, "Array index out of range", {1e300, 0, 0});
}

TEST(PointEval, ArrayElementUninitialised) {
  ModelBuilder m;
  int v = m.b.newArray("v", 3);
  m.b.storeIndexed(v, 3, m.b.constant(1), m.b.constant(5));
  Program p = m.finish(m.b.loadIndexed(v, 3, m.x(0)));
  EXPECT_EQ(value(p, {1, 0, 0}), 5.0);
  expectError(p, "Not initialized variable", {2, 0, 0});
  expectError(m.p, "Array index out of range", {4, 0, 0});
  // Out-of-range store too.
  ModelBuilder m2;
  int w = m2.b.newArray("w", 2);
  m2.b.storeIndexed(w, 2, m2.x(0), m2.b.constant(1));
  Program p2 = m2.finish(m2.b.constant(0));
  expectError(p2, "Array index out of range", {3, 0, 0});
  EXPECT_EQ(value(p2, {2, 0, 0}), 0.0);
}

TEST(PointEval, XSlotsNotAutoFilled) {
  // A program that loads an X slot with no StoreVar before it reads an uninitialised variable.
  Program p;
  Builder b(p);
  int xs = b.newArray("x", 3, SlotRole::X);
  p.result = b.load(xs);
  expectError(p, "Not initialized variable");
}

TEST(PointEval, AttributesStartAtZeroEveryPoint) {
  // s[1] = 7 only when x1 > 0; s starts at zero at every point (no state carried over).
  ModelBuilder m;
  int s = m.b.newArray("s", 2, SlotRole::S);
  m.p.sDim = 2;
  m.p.attrSlots = {s, s + 1};
  m.b.beginIf(m.b.binary(Op::Gt, m.x(0), m.b.constant(0)));
  m.b.store(s, m.b.constant(7));
  m.b.endIf();
  m.b.store(s + 1, m.b.add(m.b.load(s + 1), m.b.constant(1)));  // S slots read as initialised
  Program p = m.finish(m.b.load(s));
  PointEvaluator ev(p);
  std::vector<double> pos = {1, 0, 0}, neg = {-1, 0, 0};
  PointResult r1 = ev.eval(pos, {});
  ASSERT_EQ(r1.status, EvalStatus::Ok);
  EXPECT_EQ(r1.attrs, (std::vector<double>{7, 1}));
  PointResult r2 = ev.eval(neg, {});
  ASSERT_EQ(r2.status, EvalStatus::Ok) << r2.error;
  EXPECT_EQ(r2.value, 0.0);
  EXPECT_EQ(r2.attrs, (std::vector<double>{0, 1}));
}

TEST(PointEval, SelectAndHintAreNotStrictOnTheUntakenValue) {
  // Select evaluates both operands as values (they were computed before it); truth by EPS.
  ModelBuilder m;
  Program p = m.finish(m.b.select(m.x(0), m.x(1), m.x(2)));
  EXPECT_EQ(value(p, {1e-6, 2, 3}), 2.0);
  EXPECT_EQ(value(p, {9e-7, 2, 3}), 3.0);
}

}  // namespace
}  // namespace hfc
