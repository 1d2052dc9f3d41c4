// GradientEvaluator: forward-mode derivatives of every op match central differences of the
// point evaluator at random points (skipping points where the one-sided differences disagree,
// i.e. kinks), defined subgradients at kinks, control flow following the point value.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hfc/eval/evaluators.h"
#include "ir_fixtures.h"

namespace hfc {
namespace {

using test::ModelBuilder;

// Two smooth, non-trivial functions of x: u = 0.3 + 0.5 x1 + 0.2 x2 x3, w = 0.7 x2 - 0.4 x3 + 0.1
// x1^2.
struct Args {
  ValueId u, w, t;
};
Args smoothArgs(ModelBuilder& m) {
  auto& b = m.b;
  ValueId u = b.add(b.add(b.constant(0.3), b.mul(b.constant(0.5), m.x(0))),
                    b.mul(b.constant(0.2), b.mul(m.x(1), m.x(2))));
  ValueId w = b.add(b.sub(b.mul(b.constant(0.7), m.x(1)), b.mul(b.constant(0.4), m.x(2))),
                    b.mul(b.constant(0.1), b.sq(m.x(0))));
  ValueId t = b.add(m.x(2), b.constant(0.25));
  return {u, w, t};
}

Program opModel(Op op) {
  ModelBuilder m;
  Args a = smoothArgs(m);
  int ar = opInfo(op).arity;
  ValueId r;
  if (ar == 1)
    r = m.b.unary(op, a.u);
  else if (ar == 2)
    r = m.b.binary(op, a.u, a.w);
  else
    r = m.b.select(a.t, a.u, a.w);
  return m.finish(r);
}

// Checks the gradient against central differences at random points; returns points checked.
int checkGradient(const Program& p, double range, unsigned seed, double tol = 1e-5) {
  PointEvaluator pe(p);
  GradientEvaluator ge(p);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-range, range);
  int checked = 0;
  for (int k = 0; k < 200; ++k) {
    std::vector<double> x = {u(rng), u(rng), u(rng)};
    GradientResult g = ge.eval(x, {});
    PointResult v = pe.eval(x, {});
    EXPECT_EQ(g.status, v.status);
    if (v.status != EvalStatus::Ok) continue;
    EXPECT_EQ(g.value, v.value);
    bool ok = true;
    double fd[3];
    for (int i = 0; i < 3 && ok; ++i) {
      const double h = 1e-6;
      std::vector<double> xp = x, xm = x;
      xp[i] += h;
      xm[i] -= h;
      PointResult fp = pe.eval(xp, {}), fm = pe.eval(xm, {});
      if (fp.status != EvalStatus::Ok || fm.status != EvalStatus::Ok) {
        ok = false;
        break;
      }
      double fwd = (fp.value - v.value) / h, bwd = (v.value - fm.value) / h;
      if (std::fabs(fwd - bwd) > 1e-3 * (1 + std::fabs(fwd))) ok = false;  // kink or jump
      fd[i] = (fp.value - fm.value) / (2 * h);
    }
    if (!ok) continue;
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(g.grad[i], fd[i], tol * (1 + std::fabs(fd[i])))
          << opInfo(p.code[p.result].op).name << " d/dx" << i + 1 << " at " << x[0] << "," << x[1]
          << "," << x[2];
    ++checked;
  }
  return checked;
}

TEST(GradientEval, EveryPureOpMatchesCentralDifferences) {
  for (int k = 0; k < opCount(); ++k) {
    Op op = static_cast<Op>(k);
    if (opInfo(op).kind != OpKind::Pure || op == Op::Const || op == Op::Input || op == Op::Param)
      continue;
    SCOPED_TRACE(opInfo(op).name);
    Program p = opModel(op);
    double range = (op == Op::Exp || op == Op::Sinh || op == Op::Cosh) ? 1.5 : 1.2;
    int n = checkGradient(p, range, 7 + k);
    EXPECT_GT(n, 20) << "too few differentiable points for " << opInfo(op).name;
  }
}

TEST(GradientEval, PowBranches) {
  for (double e : {2.0, 3.0, -2.0, 0.5, 2.5, -1.5}) {
    ModelBuilder m;
    Args a = smoothArgs(m);
    ValueId base = e == std::floor(e) ? a.u : m.b.add(m.b.sq(a.u), m.b.constant(0.5));
    Program p = m.finish(m.b.binary(Op::Pow, base, m.b.constant(e)));
    SCOPED_TRACE(e);
    EXPECT_GT(checkGradient(p, 1.0, 3), 20);
  }
  // Real exponent depending on x: d/dx of a^b(x).
  ModelBuilder m;
  Args a = smoothArgs(m);
  ValueId base = m.b.add(m.b.sq(a.u), m.b.constant(0.5));
  Program p = m.finish(m.b.binary(Op::Pow, base, m.b.add(a.w, m.b.constant(0.123456))));
  EXPECT_GT(checkGradient(p, 1.0, 4, 1e-4), 10);
}

TEST(GradientEval, RFunctionsDefinedAtOrigin) {
  for (Op op : {Op::ROr, Op::RAnd, Op::RSub}) {
    ModelBuilder m;
    Program p = m.finish(m.b.binary(op, m.x(0), m.x(1)));
    GradientEvaluator ge(p);
    std::vector<double> zero = {0, 0, 0};
    GradientResult g = ge.eval(zero, {});
    ASSERT_EQ(g.status, EvalStatus::Ok);
    for (double d : g.grad) EXPECT_TRUE(std::isfinite(d));
    // Away from the origin: exact formula for ROr: d/dx1 = 1 + x1/r.
    std::vector<double> x = {3, 4, 0};
    g = ge.eval(x, {});
    double s = op == Op::RSub ? -1 : 1;
    double sq = op == Op::ROr ? 1 : -1;
    EXPECT_NEAR(g.grad[0], 1 + sq * 0.6, 1e-15);
    EXPECT_NEAR(g.grad[1], s + sq * 0.8, 1e-15);
  }
}

TEST(GradientEval, SubgradientsAtKinks) {
  ModelBuilder m;
  Program p = m.finish(m.b.add(m.b.unary(Op::Abs, m.x(0)), m.b.binary(Op::Max, m.x(1), m.x(2))));
  GradientEvaluator ge(p);
  std::vector<double> x = {0, 1, 1};
  GradientResult g = ge.eval(x, {});
  EXPECT_EQ(g.grad[0], 0.0);
  EXPECT_EQ(g.grad[1], 0.5);  // a tie: the mean of both sides
  EXPECT_EQ(g.grad[2], 0.5);
}

TEST(GradientEval, ControlFlowFollowsPointValue) {
  // if x1 > 0 then r = x1*x2 else r = -x3 endif; loop: r = r * 1.5 while i < 3
  ModelBuilder m;
  int r = m.b.newSlot("r"), i = m.b.newSlot("i");
  m.b.beginIf(m.b.binary(Op::Gt, m.x(0), m.b.constant(0)));
  m.b.store(r, m.b.mul(m.x(0), m.x(1)));
  m.b.beginElse();
  m.b.store(r, m.b.neg(m.x(2)));
  m.b.endIf();
  m.b.store(i, m.b.constant(0));
  m.b.beginLoop(10);
  m.b.loopTest(m.b.binary(Op::Lt, m.b.load(i), m.b.constant(3)));
  m.b.store(r, m.b.mul(m.b.load(r), m.b.constant(1.5)));
  m.b.store(i, m.b.add(m.b.load(i), m.b.constant(1)));
  m.b.endLoop();
  Program p = m.finish(m.b.load(r));
  GradientEvaluator ge(p);
  std::vector<double> a = {2, 3, 4}, b = {-2, 3, 4};
  GradientResult g = ge.eval(a, {});
  EXPECT_DOUBLE_EQ(g.value, 6 * 3.375);
  EXPECT_DOUBLE_EQ(g.grad[0], 3 * 3.375);
  EXPECT_DOUBLE_EQ(g.grad[1], 2 * 3.375);
  EXPECT_EQ(g.grad[2], 0.0);
  g = ge.eval(b, {});
  EXPECT_DOUBLE_EQ(g.grad[2], -3.375);
  EXPECT_EQ(checkGradient(p, 2.0, 9) > 100, true);
}

TEST(GradientEval, ErrorsAreReported) {
  ModelBuilder m;
  Program p = m.finish(m.b.unary(Op::Sqrt, m.x(0)));
  GradientEvaluator ge(p);
  std::vector<double> neg = {-1, 0, 0};
  EXPECT_EQ(ge.eval(neg, {}).status, EvalStatus::DomainError);
}

}  // namespace
}  // namespace hfc
