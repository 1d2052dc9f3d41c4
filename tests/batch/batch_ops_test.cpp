// Op coverage: every op of ops.def evaluated by the batch evaluator against the double point
// evaluator, with register and immediate operands, at points that are not a multiple of the
// chunk. The last test checks that the programs here used every row of the op table.
#include <set>

#include "hfc/eval/hf_math.h"
#include "tests/batch/batch_test_util.h"

namespace hfc::test {
namespace {

std::set<int>& covered() {
  static std::set<int> s;
  return s;
}

void noteOps(const Program& p) {
  for (const Instr& in : p.code) covered().insert(static_cast<int>(in.op));
}

int check(const Program& p, const std::string& what, const Points& pts,
          std::vector<float> params = {}) {
  EXPECT_EQ(verifyProgram(p), "") << what;
  noteOps(p);
  return expectBatchMatchesPoint(p, pts, what, 1e-4, 1e-5, params);
}

// The argument of op at input v: squeezed into the op's natural domain where it has one.
ValueId domainArg(Builder& b, Op op, ValueId v) {
  if (op == Op::Asin || op == Op::Acos) return b.mul(v, b.constant(1.0 / 3.0));
  return v;
}

void arithmeticOps() {
  const Points pts = randomPoints(1001);
  for (int o = 0; o < opCount(); ++o) {
    Op op = static_cast<Op>(o);
    if (!hfIsArithmetic(op)) continue;
    const int ar = opInfo(op).arity;
    const std::string name = opInfo(op).name;
    if (ar == 1) {
      Program p;
      Builder b(p);
      p.result = b.unary(op, domainArg(b, op, b.input(0)));
      EXPECT_GT(check(p, name, pts), 100) << name;
    } else if (ar == 2) {
      const double consts[] = {1.5, -2.0, 3.0, 0.0, 2.5};
      for (int mode = 0; mode < 3; ++mode) {
        for (double c : consts) {
          if (mode == 0 && c != consts[0]) continue;
          Program p;
          Builder b(p);
          ValueId x = b.input(0), y = b.input(1);
          ValueId k = b.constant(c);
          ValueId l = mode == 2 ? k : x, r = mode == 1 ? k : y;
          p.result = b.binary(op, l, r);
          std::string what = name + " mode " + std::to_string(mode) + " c=" + std::to_string(c);
          int n = check(p, what, pts);
          if (!(op == Op::Div && c == 0.0 && mode == 1)) {
            EXPECT_GT(n, 50) << what;
          }
        }
      }
    } else if (ar == 3) {  // Select, with every operand mode
      for (int mode = 0; mode < 4; ++mode) {
        Program p;
        Builder b(p);
        ValueId cond = b.binary(Op::Gt, b.input(0), b.input(2));
        ValueId t = mode & 1 ? b.constant(4.0) : b.input(1);
        ValueId f = mode & 2 ? b.constant(-4.0) : b.binary(Op::Mul, b.input(1), b.input(2));
        p.result = b.select(cond, t, f);
        EXPECT_GT(check(p, "select mode " + std::to_string(mode), pts), 900);
      }
      Program p;  // truth of a plain value, not 0/1
      Builder b(p);
      p.result = b.select(b.sub(b.input(0), b.input(1)), b.input(2), b.constant(9.0));
      check(p, "select on a value", pts);
    }
  }
}

void powerRules() {
  const Points pts = randomPoints(777, 2.5f, 7);
  // Integral exponents (also within 1e-6 above an integer), negative ones, real ones with
  // negative bases (NaN, skipped), a tiny base, and a run-time exponent.
  for (double e : {0.0, 1.0, 2.0, 3.0, 7.0, 3.0000001, -1.0, -3.0, 2.5, 0.5, 1e-7}) {
    Program p;
    Builder b(p);
    p.result = b.binary(Op::Pow, b.input(0), b.constant(e));
    check(p, "x^" + std::to_string(e), pts);
  }
  Program p;
  Builder b(p);
  ValueId ex = b.unary(Op::Round, b.mul(b.input(1), b.constant(2.0)));
  p.result =
      b.add(b.binary(Op::Pow, b.input(0), ex), b.binary(Op::Pow, b.constant(1.7), b.input(1)));
  EXPECT_GT(check(p, "x^round(2y) + 1.7^y", pts), 500);
  Program q;
  Builder c(q);
  q.result = c.binary(Op::Pow, c.mul(c.input(0), c.constant(1e-7)), c.constant(2.0));
  check(q, "tiny^2 is 0", pts);
}

void parametersAndConstants() {
  const Points pts = randomPoints(300);
  Program p;
  p.aDim = 2;
  Builder b(p);
  ValueId a1 = b.param(0), a2 = b.param(1);
  ValueId k = b.add(b.mul(a1, b.constant(2.0)), b.unary(Op::Sin, a2));  // uniform subexpression
  p.result = b.add(b.mul(b.input(0), k), b.binary(Op::Pow, b.input(1), a1));
  check(p, "params default 0", pts);
  check(p, "params (3, 0.5)", pts, {3.f, 0.5f});
  check(p, "params (-2, 1)", pts, {-2.f, 1.f});

  BatchEvaluator be(p);  // setParams changes the result without recompiling the Program
  std::vector<float> o1(pts.n()), o2(pts.n());
  be.eval(pts.x.data(), pts.y.data(), pts.z.data(), o1.data(), pts.n());
  std::vector<float> prm = {1.f, 0.f};
  be.setParams(prm);
  be.eval(pts.x.data(), pts.y.data(), pts.z.data(), o2.data(), pts.n());
  EXPECT_NE(o1[1], o2[1]);
}

void zeroSetHint() {
  Program p;
  Builder b(p);
  ValueId v = b.sub(b.constant(1.0), b.sq(b.input(0)));
  p.result = b.zeroSetHint(v, b.mul(v, b.constant(3.0)));
  check(p, "zerosethint", randomPoints(200));
}

// Slots, arrays with run-time indices, if/else and loops in one program (the control tests
// go further); here so that the coverage check below sees every memory and control op.
void memoryAndControl() {
  Program p;
  Builder b(p);
  int arr = b.newArray("arr", 3);
  int acc = b.newSlot("acc");
  for (int i = 0; i < 3; ++i) b.storeIndexed(arr, 3, b.constant(i + 1), b.input(i));
  b.store(acc, b.constant(0.0));
  ValueId idx = b.add(b.unary(Op::Abs, b.unary(Op::Trunc, b.input(0))), b.constant(1.0));
  b.storeIndexed(arr, 3, idx, b.constant(5.0));
  b.beginIf(b.binary(Op::Gt, b.input(1), b.constant(0.0)));
  b.store(acc, b.loadIndexed(arr, 3, b.constant(2.0)));
  b.beginElse();
  b.store(acc, b.loadIndexed(arr, 3, idx));
  b.endIf();
  b.beginLoop(50);
  b.loopTest(b.binary(Op::Lt, b.load(acc), b.constant(4.0)));
  b.store(acc, b.add(b.load(acc), b.constant(1.5)));
  b.endLoop();
  p.result = b.add(b.load(acc), b.load(arr + 2));
  check(p, "memory and control", randomPoints(513));
}

TEST(BatchOps, EveryArithmeticOpMatchesPointMode) { arithmeticOps(); }
TEST(BatchOps, PowerRules) { powerRules(); }
TEST(BatchOps, ParametersAndConstantsFold) { parametersAndConstants(); }
TEST(BatchOps, ZeroSetHintIsItsValue) { zeroSetHint(); }
TEST(BatchOps, MemoryAndControlOps) { memoryAndControl(); }

// Runs every program above again (ctest runs each test in its own process) and checks that
// together they used every row of the op table.
TEST(BatchOps, EveryOpOfTheTableWasExercised) {
  covered().clear();
  arithmeticOps();
  powerRules();
  parametersAndConstants();
  zeroSetHint();
  memoryAndControl();
  for (int o = 0; o < opCount(); ++o)
    EXPECT_TRUE(covered().count(o)) << "no batch test uses op " << opInfo(static_cast<Op>(o)).name;
}

}  // namespace
}  // namespace hfc::test
