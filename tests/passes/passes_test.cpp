// Each pass on hand-built programs: the semantics are unchanged and the program shrinks as
// expected; strict point-mode errors survive optimisation.
#include <gtest/gtest.h>

#include "hfc/passes/passes.h"
#include "ir_fixtures.h"
#include "pass_check.h"

namespace hfc {
namespace {

using test::countOp;
using test::expectSameSemantics;
using test::ModelBuilder;

// sphere-like straight-line model as the lowering emits it:
//   r = x1*x1 + x2*x2 + x3*x3; my_model = 1 - r;  (with a local array copy of x)
Program straightLine() {
  ModelBuilder m;
  int xt = m.b.newArray("xt", 3);
  for (int i = 0; i < 3; ++i) m.b.store(xt + i, m.x(i));
  int r = m.b.newSlot("r");
  ValueId s = m.b.constant(0);
  for (int i = 0; i < 3; ++i) s = m.b.add(s, m.b.mul(m.b.load(xt + i), m.b.load(xt + i)));
  m.b.store(r, s);
  return m.finish(m.b.sub(m.b.constant(1), m.b.load(r)));
}

TEST(Passes, ForwardingMakesStraightLineCodePureSsa) {
  Program p0 = straightLine();
  Program p = p0;
  ASSERT_TRUE(forwardStores(p));
  EXPECT_EQ(countOp(p, Op::LoadVar), 0);
  expectSameSemantics(p0, p);
  optimize(p);
  EXPECT_EQ(countOp(p, Op::LoadVar), 0);
  EXPECT_EQ(countOp(p, Op::StoreVar), 0);  // no attribute slots: all stores dead
  EXPECT_EQ(countOp(p, Op::Input), 3);
  EXPECT_EQ(countOp(p, Op::Mul), 3);
  EXPECT_EQ(countOp(p, Op::Add), 2);  // 0 + a folded away
  expectSameSemantics(p0, p);
}

TEST(Passes, ConstantIndexedAccessBecomesForwarded) {
  ModelBuilder m;
  int v = m.b.newArray("v", 3);
  m.b.storeIndexed(v, 3, m.b.constant(2), m.x(0));
  Program p0 = m.finish(m.b.loadIndexed(v, 3, m.b.constant(2.4)));
  Program p = p0;
  optimize(p);
  EXPECT_EQ(countOp(p, Op::LoadIdx) + countOp(p, Op::StoreIdx) + countOp(p, Op::LoadVar), 0);
  expectSameSemantics(p0, p);
}

TEST(Passes, OutOfRangeConstantIndexIsKept) {
  ModelBuilder m;
  int v = m.b.newArray("v", 3);
  m.b.storeIndexed(v, 3, m.b.constant(1), m.x(0));
  Program p0 = m.finish(m.b.loadIndexed(v, 3, m.b.constant(4)));
  Program p = p0;
  optimize(p);
  EXPECT_EQ(countOp(p, Op::LoadIdx), 1);
  PointEvaluator ev(p);
  std::vector<double> x = {1, 2, 3};
  EXPECT_EQ(ev.eval(x, {}).status, EvalStatus::DomainError);
}

TEST(Passes, ConstantFolding) {
  Program p0;
  Builder b(p0);
  ValueId c = b.add(b.mul(b.constant(2), b.constant(3)), b.unary(Op::Sqrt, b.constant(16)));
  p0.result = b.add(b.input(0), c);
  Program p = p0;
  optimize(p);
  EXPECT_EQ(p.code.size(), 3u);  // input, const 10, add
  EXPECT_EQ(countOp(p, Op::Const), 1);
  expectSameSemantics(p0, p);
}

TEST(Passes, FoldingKeepsErrors) {
  for (auto [op, a, b] :
       {std::tuple{Op::Div, 1.0, 0.0}, {Op::Pow, 0.0, -1.0}, {Op::Pow, -8.0, 0.3}}) {
    Program p0;
    Builder bd(p0);
    p0.result = bd.binary(op, bd.constant(a), bd.constant(b));
    Program p = p0;
    optimize(p);
    EXPECT_EQ(countOp(p, op), 1);
    PointEvaluator ev(p);
    EXPECT_EQ(ev.eval({}, {}).status, EvalStatus::DomainError);
  }
  Program p0;
  Builder bd(p0);
  p0.result = bd.unary(Op::Sqrt, bd.constant(-1));
  optimize(p0);
  EXPECT_EQ(countOp(p0, Op::Sqrt), 1);
}

TEST(Passes, PowTwoBecomesSquare) {
  ModelBuilder m;
  Program p0 = m.finish(m.b.binary(Op::Pow, m.x(0), m.b.constant(2)));
  Program p = p0;
  optimize(p);
  EXPECT_EQ(countOp(p, Op::Pow), 0);
  EXPECT_EQ(countOp(p, Op::Square), 1);
  expectSameSemantics(p0, p);
  // Exponent 3 stays Pow (exact repeated multiplication).
  ModelBuilder m3;
  Program q = m3.finish(m3.b.binary(Op::Pow, m3.x(0), m3.b.constant(3)));
  optimize(q);
  EXPECT_EQ(countOp(q, Op::Pow), 1);
}

TEST(Passes, AlgebraicIdentities) {
  ModelBuilder m;
  ValueId x = m.x(0);
  ValueId e = m.b.mul(m.b.add(x, m.b.constant(0)), m.b.constant(1));
  e = m.b.neg(m.b.neg(m.b.div(e, m.b.constant(1))));
  Program p0 = m.finish(m.b.sub(e, m.b.constant(0)));
  Program p = p0;
  optimize(p);
  EXPECT_EQ(p.code.size(), 1u);  // just the input
  expectSameSemantics(p0, p);
}

TEST(Passes, CseMergesDuplicates) {
  ModelBuilder m;
  ValueId a = m.b.add(m.x(0), m.x(1));
  ValueId b = m.b.add(m.x(1), m.x(0));  // commutative duplicate
  ValueId s1 = m.b.unary(Op::Sin, a), s2 = m.b.unary(Op::Sin, b);
  Program p0 = m.finish(m.b.mul(s1, s2));
  Program p = p0;
  optimize(p);
  EXPECT_EQ(countOp(p, Op::Add), 1);
  EXPECT_EQ(countOp(p, Op::Sin), 1);
  EXPECT_EQ(countOp(p, Op::Input), 2);
  expectSameSemantics(p0, p);
}

TEST(Passes, CseRespectsRegions) {
  // The same expression in both branches must not be merged across the Else.
  ModelBuilder m;
  int r = m.b.newSlot("r");
  m.b.beginIf(m.b.binary(Op::Gt, m.x(0), m.b.constant(0)));
  m.b.store(r, m.b.unary(Op::Sin, m.x(1)));
  m.b.beginElse();
  m.b.store(r, m.b.add(m.b.unary(Op::Sin, m.x(1)), m.b.constant(1)));
  m.b.endIf();
  Program p0 = m.finish(m.b.load(r));
  Program p = p0;
  eliminateCommonSubexpressions(p);
  EXPECT_EQ(countOp(p, Op::Sin), 2);
  expectSameSemantics(p0, p);
  optimize(p);  // if-conversion makes both arms straight-line: now one sin
  EXPECT_EQ(countOp(p, Op::Sin), 1);
  expectSameSemantics(p0, p);
}

TEST(Passes, DceDropsUnusedValuesButKeepsTraps) {
  ModelBuilder m;
  m.b.unary(Op::Cos, m.x(0));        // unused, cannot trap: removed
  m.b.div(m.b.constant(1), m.x(1));  // unused, may trap: kept (strict)
  int t = m.b.newSlot("t");
  m.b.store(t, m.b.unary(Op::Sqrt, m.x(2)));  // dead store; sqrt may trap: kept
  Program p0 = m.finish(m.x(0));
  Program p = p0;
  optimize(p);
  EXPECT_EQ(countOp(p, Op::Cos), 0);
  EXPECT_EQ(countOp(p, Op::Div), 1);
  EXPECT_EQ(countOp(p, Op::Sqrt), 1);
  EXPECT_EQ(countOp(p, Op::StoreVar), 0);
  expectSameSemantics(p0, p);
  PointEvaluator ev(p);
  std::vector<double> x = {1, 0, 1};
  EXPECT_EQ(ev.eval(x, {}).status, EvalStatus::DomainError);
  // The evaluation tape drops them.
  prepareEvaluationTape(p);
  EXPECT_EQ(p.code.size(), 1u);
}

TEST(Passes, SqrtOfSumOfSquaresIsNotATrap) {
  ModelBuilder m;
  m.b.unary(Op::Sqrt, m.b.add(m.b.sq(m.x(0)), m.b.mul(m.x(1), m.x(1))));  // unused
  Program p = m.finish(m.x(2));
  optimize(p);
  EXPECT_EQ(p.code.size(), 1u);
}

TEST(Passes, AttributeStoresAreKept) {
  ModelBuilder m;
  int s = m.b.newArray("s", 2, SlotRole::S);
  m.p.attrSlots = {s, s + 1};
  m.b.store(s, m.x(0));
  m.b.store(s, m.x(1));  // overwrites: the first store is dead
  Program p0 = m.finish(m.x(2));
  Program p = p0;
  optimize(p);
  EXPECT_EQ(countOp(p, Op::StoreVar), 1);
  expectSameSemantics(p0, p);
}

TEST(Passes, ForwardingAcrossIfKeepsUninitialisedErrors) {
  // r assigned only in the then-branch; after the If, r is unknown: the load stays.
  ModelBuilder m;
  int r = m.b.newSlot("r"), q = m.b.newSlot("q");
  m.b.store(q, m.b.add(m.x(1), m.b.constant(2)));
  m.b.beginIf(m.b.binary(Op::Gt, m.x(0), m.b.constant(0)));
  m.b.store(r, m.b.mul(m.b.load(q), m.b.load(q)));
  m.b.endIf();
  Program p0 = m.finish(m.b.add(m.b.load(r), m.b.load(q)));
  Program p = p0;
  optimize(p);
  EXPECT_EQ(countOp(p, Op::LoadVar), 1);  // only r after the If
  expectSameSemantics(p0, p);
  PointEvaluator ev(p);
  std::vector<double> neg = {-1, 0, 0};
  EXPECT_EQ(ev.eval(neg, {}).status, EvalStatus::DomainError);
}

TEST(Passes, ConstantIfIsRemoved) {
  ModelBuilder m;
  int r = m.b.newSlot("r");
  m.b.beginIf(m.b.binary(Op::Lt, m.b.constant(1), m.b.constant(2)));
  m.b.store(r, m.x(0));
  m.b.beginElse();
  m.b.store(r, m.x(1));
  m.b.endIf();
  Program p0 = m.finish(m.b.load(r));
  Program p = p0;
  optimize(p);
  EXPECT_FALSE(p.hasControlFlow());
  EXPECT_EQ(p.code.size(), 1u);
  expectSameSemantics(p0, p);
}

TEST(Passes, StripAnalysisHints) {
  ModelBuilder m;
  ValueId v = m.b.unary(Op::Sqrt, m.b.add(m.b.sq(m.x(0)), m.b.constant(1)));
  ValueId poly = m.b.mul(m.b.sq(m.x(1)), m.b.constant(3));
  Program p0 = m.finish(m.b.zeroSetHint(v, poly));
  Program p = p0;
  optimize(p);
  EXPECT_EQ(countOp(p, Op::ZeroSetHint), 1);  // optimize() keeps the hint
  EXPECT_EQ(countOp(p, Op::Mul), 1);
  ASSERT_TRUE(stripAnalysisHints(p));
  optimize(p);
  EXPECT_EQ(countOp(p, Op::ZeroSetHint), 0);
  EXPECT_EQ(countOp(p, Op::Mul), 0);
  expectSameSemantics(p0, p);
}

TEST(Passes, LoopSemanticsPreserved) {
  ModelBuilder m;
  int i = m.b.newSlot("i"), s = m.b.newSlot("s");
  m.b.store(i, m.b.constant(0));
  m.b.store(s, m.x(1));
  m.b.beginLoop(50);
  m.b.loopTest(m.b.binary(Op::Lt, m.b.load(i), m.b.mul(m.x(0), m.b.constant(4))));
  m.b.store(s, m.b.add(m.b.load(s), m.b.unary(Op::Sin, m.b.load(i))));
  m.b.store(i, m.b.add(m.b.load(i), m.b.constant(1)));
  m.b.endLoop();
  Program p0 = m.finish(m.b.load(s));
  Program p = p0;
  optimize(p);
  EXPECT_LT(p.code.size(), p0.code.size());
  expectSameSemantics(p0, p, 300, 20.0);  // includes loop-cap points
}

// i = 0; s = x2; while i < bound loop s = s * 0.5 + x1; i = i + 1; endloop
Program countLoop(double bound, int cap, bool dataBound = false) {
  ModelBuilder m;
  int i = m.b.newSlot("i"), s = m.b.newSlot("s");
  m.b.store(i, m.b.constant(0));
  m.b.store(s, m.x(1));
  m.b.beginLoop(cap);
  ValueId b = dataBound ? m.b.add(m.x(2), m.b.constant(bound)) : m.b.constant(bound);
  m.b.loopTest(m.b.binary(Op::Lt, m.b.load(i), b));
  m.b.store(s, m.b.add(m.b.mul(m.b.load(s), m.b.constant(0.5)), m.x(0)));
  m.b.store(i, m.b.add(m.b.load(i), m.b.constant(1)));
  m.b.endLoop();
  return m.finish(m.b.load(s));
}

TEST(Passes, UnrollKnownTripCount) {
  Program p0 = countLoop(5, 100);
  Program p = p0;
  ASSERT_TRUE(unrollLoops(p));
  EXPECT_EQ(countOp(p, Op::Loop), 0);
  expectSameSemantics(p0, p);
  optimize(p);
  EXPECT_FALSE(p.hasControlFlow());
  EXPECT_EQ(countOp(p, Op::LoadVar), 0);
  EXPECT_EQ(countOp(p, Op::Mul), 5);
  expectSameSemantics(p0, p);
  // Zero iterations.
  Program z0 = countLoop(0, 100), z = z0;
  optimize(z);
  EXPECT_FALSE(z.hasControlFlow());
  expectSameSemantics(z0, z);
}

TEST(Passes, UnrollRespectsCapAndLimits) {
  Program c0 = countLoop(5, 3), c = c0;  // the point mode reports the cap: keep the loop
  optimize(c);
  EXPECT_EQ(countOp(c, Op::Loop), 1);
  PointEvaluator ev(c);
  std::vector<double> x = {1, 1, 1};
  EXPECT_EQ(ev.eval(x, {}).status, EvalStatus::LoopCap);
  Program d0 = countLoop(2, 100, true), d = d0;  // data-dependent bound
  optimize(d);
  EXPECT_EQ(countOp(d, Op::Loop), 1);
  expectSameSemantics(d0, d, 300, 4.0);
  Program l0 = countLoop(1000, 100000), l = l0;  // beyond maxTripCount
  optimize(l);
  EXPECT_EQ(countOp(l, Op::Loop), 1);
}

// if x1 > 0.5 then px = x1 - 1 else py = x2 * 2 endif
Program smallIf(bool trapping, bool initialised) {
  ModelBuilder m;
  int px = m.b.newSlot("px"), py = m.b.newSlot("py");
  if (initialised) {
    m.b.store(px, m.x(0));
    m.b.store(py, m.x(1));
  }
  m.b.beginIf(m.b.binary(Op::Gt, m.x(0), m.b.constant(0.5)));
  ValueId v = trapping ? m.b.div(m.b.constant(1), m.x(2)) : m.b.sub(m.x(0), m.b.constant(1));
  m.b.store(px, v);
  m.b.beginElse();
  m.b.store(py, m.b.mul(m.x(1), m.b.constant(2)));
  m.b.endIf();
  return m.finish(m.b.add(m.b.load(px), m.b.load(py)));
}

TEST(Passes, IfConversion) {
  Program p0 = smallIf(false, true), p = p0;
  forwardStores(p);  // the arms' loads of x become the inputs
  ASSERT_TRUE(convertIfs(p));
  expectSameSemantics(p0, p);
  optimize(p);
  EXPECT_FALSE(p.hasControlFlow());
  EXPECT_EQ(countOp(p, Op::Select), 2);
  EXPECT_EQ(countOp(p, Op::LoadVar), 0);
  expectSameSemantics(p0, p);
  // A branch that may trap stays a branch (1/x3 is only evaluated where x1 > 0.5).
  Program t0 = smallIf(true, true), t = t0;
  forwardStores(t);
  EXPECT_FALSE(convertIfs(t));
  optimize(t);
  EXPECT_TRUE(t.hasControlFlow());
  expectSameSemantics(t0, t);
  // A slot that may be uninitialised before the If keeps its error path.
  Program u0 = smallIf(false, false), u = u0;
  optimize(u);
  EXPECT_TRUE(u.hasControlFlow());
  expectSameSemantics(u0, u);
}

}  // namespace
}  // namespace hfc
