// IntervalEvaluator: containment of the point values (status Ok) on random boxes for every
// op, for control flow and for random programs; the empty interval where no point has a
// value; tightness on simple cases; the loop cap gives [-inf, inf].
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "hfc/eval/evaluators.h"
#include "ir_fixtures.h"
#include "random_programs.h"

namespace hfc {
namespace {

using test::ModelBuilder;

// Samples `boxes` random boxes (centre in [-range, range]^3, widths from tiny to large);
// every point value (corners and random inner points) must lie in the enclosure.
// Returns the number of point values checked.
int checkContainment(const Program& p, double range, unsigned seed, int boxes = 150,
                     std::vector<double> params = {0.5, -1.5}) {
  PointEvaluator pe(p);
  IntervalEvaluator ie(p);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-range, range), u01(0, 1);
  const double widths[] = {0, 1e-9, 1e-3, 0.1, 0.7, 3};
  int checked = 0;
  for (int b = 0; b < boxes; ++b) {
    Interval box[3];
    for (auto& iv : box) {
      double c = u(rng), w = widths[rng() % 6];
      if (rng() % 8 == 0) c = std::round(c);  // integers and zero: kinks, poles, branch points
      iv = {c - w / 2, c + w / 2};
    }
    Interval r = ie.eval(box, params);
    for (int k = 0; k < 40; ++k) {
      std::vector<double> x(3);
      for (int i = 0; i < 3; ++i) {
        double t = k < 8 ? ((k >> i) & 1) : u01(rng);
        x[i] = std::clamp(box[i].lo + t * (box[i].hi - box[i].lo), box[i].lo, box[i].hi);
      }
      PointResult v = pe.eval(x, params);
      if (v.status != EvalStatus::Ok || std::isnan(v.value)) continue;
      ++checked;
      EXPECT_TRUE(r.contains(v.value))
          << "value " << v.value << " at " << x[0] << "," << x[1] << "," << x[2] << " not in ["
          << r.lo << ", " << r.hi << "] for box [" << box[0].lo << "," << box[0].hi << "]x["
          << box[1].lo << "," << box[1].hi << "]x[" << box[2].lo << "," << box[2].hi << "]\n"
          << printProgram(p);
      if (!r.contains(v.value)) return checked;
    }
  }
  return checked;
}

TEST(IntervalEval, EveryPureOpContainsPointValues) {
  for (int k = 0; k < opCount(); ++k) {
    Op op = static_cast<Op>(k);
    if (opInfo(op).kind != OpKind::Pure || op == Op::Const || op == Op::Input || op == Op::Param)
      continue;
    SCOPED_TRACE(opInfo(op).name);
    Program p = test::opProgram(op);
    EXPECT_GT(checkContainment(p, 3.0, 11 + k), 100);
    // Scaled arguments reach other parts of the domains (|v| <= 1 for asin, near-zero divisors).
    ModelBuilder m;
    ValueId a = m.b.mul(m.x(0), m.b.constant(0.37)), b = m.b.mul(m.x(1), m.b.constant(1e-6));
    int ar = opInfo(op).arity;
    ValueId r = ar == 1   ? m.b.unary(op, a)
                : ar == 2 ? m.b.binary(op, a, b)
                          : m.b.select(b, a, m.x(2));
    EXPECT_GT(checkContainment(m.finish(r), 3.0, 101 + k), 50);
  }
}

TEST(IntervalEval, PowWithConstantAndVariableExponents) {
  for (double e : {2.0, 3.0, 4.0, -1.0, -2.0, 0.0, 0.5, 1.5, -0.5, 3.0000001, 2.9999999}) {
    ModelBuilder m;
    Program p = m.finish(m.b.binary(Op::Pow, m.x(0), m.b.constant(e)));
    SCOPED_TRACE(e);
    EXPECT_GT(checkContainment(p, 3.0, 5), 100);
  }
  ModelBuilder m;
  Program p = m.finish(m.b.binary(Op::Pow, m.x(0), m.b.unary(Op::Round, m.x(1))));
  EXPECT_GT(checkContainment(p, 3.0, 6), 100);
  ModelBuilder m2;
  Program q = m2.finish(m2.b.binary(Op::Pow, m2.b.unary(Op::Abs, m2.x(0)), m2.x(1)));
  EXPECT_GT(checkContainment(q, 3.0, 7), 100);
}

TEST(IntervalEval, Tightness) {
  ModelBuilder m;
  Program p = m.finish(m.b.add(m.b.sq(m.x(0)), m.b.binary(Op::Pow, m.x(1), m.b.constant(2))));
  IntervalEvaluator ie(p);
  Interval box[3] = {{-1, 2}, {-3, -2}, {0, 0}};
  Interval r = ie.eval(box, {});
  EXPECT_NEAR(r.lo, 4, 1e-12);  // x^2 over [-1,2] is [0,4]: the dependency is respected
  EXPECT_NEAR(r.hi, 13, 1e-12);
  // R-functions by monotonicity: union of x1 and x2 over a box is [ror(lo,lo), ror(hi,hi)].
  ModelBuilder u;
  Program q = u.finish(u.b.binary(Op::ROr, u.x(0), u.x(1)));
  Interval box2[3] = {{1, 2}, {3, 4}, {0, 0}};
  Interval rq = IntervalEvaluator(q).eval(box2, {});
  EXPECT_NEAR(rq.lo, 4 + std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(rq.hi, 6 + std::sqrt(20.0), 1e-12);
  // sin over [0, pi] reaches its maximum 1.
  ModelBuilder s;
  Program ps = s.finish(s.b.unary(Op::Sin, s.x(0)));
  Interval box3[3] = {{0, 3.1}, {0, 0}, {0, 0}};
  Interval rs = IntervalEvaluator(ps).eval(box3, {});
  EXPECT_EQ(rs.hi, 1.0);
  EXPECT_LT(rs.lo, 1e-15);
  EXPECT_GT(rs.lo, -1e-15);
}

TEST(IntervalEval, EmptyWhereEveryPointIsAnError) {
  ModelBuilder m;
  Program p = m.finish(m.b.unary(Op::Sqrt, m.x(0)));
  IntervalEvaluator ie(p);
  Interval neg[3] = {{-2, -1}, {0, 0}, {0, 0}};
  EXPECT_TRUE(ie.eval(neg, {}).empty());
  Interval mixed[3] = {{-2, 4}, {0, 0}, {0, 0}};
  Interval r = ie.eval(mixed, {});
  EXPECT_EQ(r.lo, 0.0);
  EXPECT_NEAR(r.hi, 2.0, 1e-15);
  // Division by a divisor inside (-EPS, EPS) everywhere: empty; straddling: bounded hull.
  ModelBuilder d;
  Program q = d.finish(d.b.div(d.b.constant(1), d.x(0)));
  IntervalEvaluator qe(q);
  Interval tiny[3] = {{-5e-7, 5e-7}, {0, 0}, {0, 0}};
  EXPECT_TRUE(qe.eval(tiny, {}).empty());
  Interval straddle[3] = {{-1, 1}, {0, 0}, {0, 0}};
  Interval rq = qe.eval(straddle, {});
  EXPECT_LE(rq.lo, -1e6);
  EXPECT_GE(rq.hi, 1e6);
}

TEST(IntervalEval, UndecidedIfHullsBothBranches) {
  // if x1 > 0 then r = 10 + x2 else r = -10 endif
  ModelBuilder m;
  int r = m.b.newSlot("r");
  m.b.beginIf(m.b.binary(Op::Gt, m.x(0), m.b.constant(0)));
  m.b.store(r, m.b.add(m.b.constant(10), m.x(1)));
  m.b.beginElse();
  m.b.store(r, m.b.constant(-10));
  m.b.endIf();
  Program p = m.finish(m.b.load(r));
  IntervalEvaluator ie(p);
  Interval both[3] = {{-1, 1}, {0, 1}, {0, 0}};
  Interval rb = ie.eval(both, {});
  EXPECT_EQ(rb.lo, -10.0);
  EXPECT_NEAR(rb.hi, 11.0, 1e-12);
  Interval thenOnly[3] = {{0.5, 1}, {0, 1}, {0, 0}};
  EXPECT_NEAR(ie.eval(thenOnly, {}).lo, 10.0, 1e-12);
  EXPECT_GT(checkContainment(p, 2.0, 3), 100);
}

TEST(IntervalEval, UninitialisedOnOneBranchIgnoresThatBranch) {
  ModelBuilder m;
  int r = m.b.newSlot("r");
  m.b.beginIf(m.b.binary(Op::Gt, m.x(0), m.b.constant(0)));
  m.b.store(r, m.b.constant(5));
  m.b.endIf();
  Program p = m.finish(m.b.load(r));
  IntervalEvaluator ie(p);
  Interval box[3] = {{-1, 1}, {0, 0}, {0, 0}};
  Interval v = ie.eval(box, {});
  EXPECT_EQ(v.lo, 5.0);
  EXPECT_EQ(v.hi, 5.0);
  Interval negBox[3] = {{-1, -0.5}, {0, 0}, {0, 0}};
  EXPECT_TRUE(ie.eval(negBox, {}).empty());
}

Program countingLoop(int cap, bool boxDependent) {
  // i = 0; s = 0; while i < (boxDependent ? 3 + x1 : 5) loop s = s + x2; i = i + 1; endloop
  ModelBuilder m;
  int i = m.b.newSlot("i"), s = m.b.newSlot("s");
  m.b.store(i, m.b.constant(0));
  m.b.store(s, m.b.constant(0));
  m.b.beginLoop(cap);
  ValueId bound = boxDependent ? m.b.add(m.b.constant(3), m.x(0)) : m.b.constant(5);
  m.b.loopTest(m.b.binary(Op::Lt, m.b.load(i), bound));
  m.b.store(s, m.b.add(m.b.load(s), m.x(1)));
  m.b.store(i, m.b.add(m.b.load(i), m.b.constant(1)));
  m.b.endLoop();
  return m.finish(m.b.load(s));
}

TEST(IntervalEval, Loops) {
  Program p = countingLoop(100, false);
  Interval box[3] = {{0, 0}, {1, 2}, {0, 0}};
  Interval r = IntervalEvaluator(p).eval(box, {});
  EXPECT_NEAR(r.lo, 5, 1e-12);
  EXPECT_NEAR(r.hi, 10, 1e-12);
  Program q = countingLoop(100, true);
  Interval box2[3] = {{-1, 1.5}, {1, 1}, {0, 0}};  // 2 to 5 iterations
  Interval rq = IntervalEvaluator(q).eval(box2, {});
  EXPECT_NEAR(rq.lo, 2, 1e-12);
  EXPECT_NEAR(rq.hi, 5, 1e-12);
  EXPECT_GT(checkContainment(q, 3.0, 4), 100);
  // The cap: condition still possibly true after cap iterations -> [-inf, inf].
  Program c = countingLoop(3, true);
  Interval rc = IntervalEvaluator(c).eval(box2, {});
  EXPECT_TRUE(std::isinf(rc.lo) && std::isinf(rc.hi));
  Interval few[3] = {{-2, -1}, {1, 1}, {0, 0}};  // at most 2 iterations: below the cap
  EXPECT_NEAR(IntervalEvaluator(c).eval(few, {}).hi, 2, 1e-12);
}

TEST(IntervalEval, StuckLoopStopsEarly) {
  // while x1 > 0 loop t = 1; endloop  (never ends where x1 > 0): detected by the repeated state
  ModelBuilder m;
  int t = m.b.newSlot("t");
  m.b.store(t, m.b.constant(0));
  m.b.beginLoop(1000000000);
  m.b.loopTest(m.b.binary(Op::Gt, m.x(0), m.b.constant(0)));
  m.b.store(t, m.b.constant(1));
  m.b.endLoop();
  Program p = m.finish(m.b.load(t));
  Interval box[3] = {{-1, 1}, {0, 0}, {0, 0}};
  Interval r = IntervalEvaluator(p).eval(box, {});
  EXPECT_TRUE(std::isinf(r.hi));
}

TEST(IntervalEval, Arrays) {
  ModelBuilder m;
  int v = m.b.newArray("v", 3);
  for (int k = 0; k < 3; ++k)
    m.b.storeIndexed(v, 3, m.b.constant(k + 1), m.b.constant(10.0 * (k + 1)));
  m.b.storeIndexed(v, 3, m.x(1), m.b.constant(-5));
  Program p = m.finish(m.b.loadIndexed(v, 3, m.x(0)));
  Interval box[3] = {{0.6, 2.4}, {2.7, 3.2}, {0, 0}};  // reads v[1..2]; writes v[3]
  Interval r = IntervalEvaluator(p).eval(box, {});
  EXPECT_EQ(r.lo, 10.0);
  EXPECT_EQ(r.hi, 20.0);
  EXPECT_GT(checkContainment(p, 3.0, 8), 100);
}

TEST(IntervalEval, EvalSegmentEnclosesTheRay) {
  ModelBuilder m;
  Program p = m.finish(m.b.sub(m.b.constant(1), m.b.add(m.b.sq(m.x(0)), m.b.sq(m.x(1)))));
  IntervalEvaluator ie(p);
  PointEvaluator pe(p);
  double o[3] = {-3, 0.1, 0}, d[3] = {1, 0, 0};
  Interval r = ie.evalSegment(o, d, {1.5, 2.5}, {});
  for (double t = 1.5; t <= 2.5; t += 0.01) {
    std::vector<double> x = {o[0] + t * d[0], o[1] + t * d[1], 0};
    EXPECT_TRUE(r.contains(pe.eval(x, {}).value));
  }
  EXPECT_FALSE(ie.evalSegment(o, d, {0, 1}, {}).contains(0));  // far from the circle
}

TEST(IntervalEval, RandomProgramsContainPointValues) {
  int checked = 0;
  for (unsigned seed = 1; seed <= 120; ++seed) {
    test::Gen g(seed);
    Program p = g.build();
    SCOPED_TRACE(seed);
    checked += checkContainment(p, 3.0, seed, 30);
    if (HasFailure()) break;
  }
  EXPECT_GT(checked, 10000);
}

}  // namespace
}  // namespace hfc
