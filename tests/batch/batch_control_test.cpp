// Masked control flow in the batch evaluator: if/else diverging across lanes (nested), loops
// with per-lane trip counts, the loop cap, attributes, and every chunk size with n not a
// multiple of the chunk.
#include <cmath>

#include "hfc/batch/run_tape.h"
#include "tests/batch/batch_test_util.h"

namespace hfc::test {
namespace {

// if x > 0 { if y > 0 { r = 1 } else { r = 2 + y } } else { r = 3 + z };  r * (1 + x*x)
Program nestedIf() {
  Program p;
  Builder b(p);
  int r = b.newSlot("r");
  ValueId x = b.input(0), y = b.input(1), z = b.input(2);
  b.beginIf(b.binary(Op::Gt, x, b.constant(0)));
  b.beginIf(b.binary(Op::Gt, y, b.constant(0)));
  b.store(r, b.constant(1));
  b.beginElse();
  b.store(r, b.add(b.constant(2), y));
  b.endIf();
  b.beginElse();
  b.store(r, b.add(b.constant(3), z));
  b.endIf();
  p.result = b.mul(b.load(r), b.add(b.constant(1), b.sq(x)));
  return p;
}

// i = 0; s = 0; while i < |x| * 4 { s = s + y; j = 0; while j < i { s = s + 0.1; j = j + 1 }
// i = i + 1 }; s + i
Program dataLoop(int cap = 0) {
  Program p;
  Builder b(p);
  int i = b.newSlot("i"), s = b.newSlot("s"), j = b.newSlot("j");
  b.store(i, b.constant(0));
  b.store(s, b.constant(0));
  b.beginLoop(cap);
  b.loopTest(b.binary(Op::Lt, b.load(i), b.mul(b.unary(Op::Abs, b.input(0)), b.constant(4))));
  b.store(s, b.add(b.load(s), b.input(1)));
  b.store(j, b.constant(0));
  b.beginLoop(cap);
  b.loopTest(b.binary(Op::Lt, b.load(j), b.load(i)));
  b.store(s, b.add(b.load(s), b.constant(0.1)));
  b.store(j, b.add(b.load(j), b.constant(1)));
  b.endLoop();
  b.store(i, b.add(b.load(i), b.constant(1)));
  b.endLoop();
  p.result = b.add(b.load(s), b.load(i));
  return p;
}

TEST(BatchControl, DivergentNestedIfEveryChunkAndRaggedN) {
  const Program p = nestedIf();
  for (int c : batch::kChunkSizes) {
    batch::forceChunk(c);
    for (int n : {1, 15, 16, 17, 63, 65, 127, 129, 511, 513, 1000}) {
      Points pts = randomPoints(n, 3.f, static_cast<unsigned>(n));
      EXPECT_EQ(expectBatchMatchesPoint(p, pts, "nested if, chunk " + std::to_string(c)), n);
    }
  }
  batch::forceChunk(0);
}

TEST(BatchControl, UniformBranchesAreSkippedCorrectly) {
  // All lanes take the same side: the other part is skipped whole.
  const Program p = nestedIf();
  Points pos = randomPoints(300), neg = randomPoints(300);
  for (int i = 0; i < 300; ++i) {
    pos.x[i] = std::fabs(pos.x[i]) + 0.1f;
    pos.y[i] = std::fabs(pos.y[i]) + 0.1f;
    neg.x[i] = -std::fabs(neg.x[i]) - 0.1f;
  }
  expectBatchMatchesPoint(p, pos, "all then");
  expectBatchMatchesPoint(p, neg, "all else");
}

TEST(BatchControl, LoopsWithPerLaneTripCounts) {
  const Program p = dataLoop();
  for (int c : {16, 128, 512}) {
    batch::forceChunk(c);
    EXPECT_EQ(expectBatchMatchesPoint(p, randomPoints(777, 3.f, 3), "nested loops", 1e-4, 1e-4),
              777);
  }
  batch::forceChunk(0);
  BatchEvaluator be(p);
  Points pts = randomPoints(100);
  std::vector<float> out(100);
  be.eval(pts.x.data(), pts.y.data(), pts.z.data(), out.data(), 100);
  EXPECT_FALSE(be.loopCapHit());
}

TEST(BatchControl, LoopCapIsRecordedAndReset) {
  Program p;
  Builder b(p);
  int k = b.newSlot("k");
  b.store(k, b.constant(0));
  b.beginLoop(30);
  b.loopTest(b.binary(Op::Gt, b.input(0), b.constant(-100)));  // never false here
  b.store(k, b.add(b.load(k), b.constant(1)));
  b.endLoop();
  p.result = b.load(k);
  Points pts = randomPoints(40);
  PointEvaluator pe(p);
  double x0[3] = {pts.x[0], pts.y[0], pts.z[0]};
  EXPECT_EQ(pe.eval(x0, {}).status, EvalStatus::LoopCap);
  BatchEvaluator be(p);
  std::vector<float> out(40);
  be.eval(pts.x.data(), pts.y.data(), pts.z.data(), out.data(), 40);
  EXPECT_TRUE(be.loopCapHit());
  EXPECT_TRUE(std::isnan(out[5]));  // the body ran cap times, then the loop stopped: no value
  be.resetLoopCap();
  EXPECT_FALSE(be.loopCapHit());
  // Lanes that leave early are not held back by lanes that hit the cap.
  for (int i = 0; i < 40; i += 2) pts.x[i] = -200.f;
  be.eval(pts.x.data(), pts.y.data(), pts.z.data(), out.data(), 40);
  EXPECT_TRUE(be.loopCapHit());
  EXPECT_EQ(out[0], 0.f);
  EXPECT_TRUE(std::isnan(out[1]));
}

TEST(BatchControl, AttributesStartAtZeroAndFollowBranches) {
  Program p;
  p.sDim = 2;
  Builder b(p);
  int s = b.newArray("s", 2, SlotRole::S);
  p.attrSlots = {s, s + 1};
  b.beginIf(b.binary(Op::Gt, b.input(0), b.constant(0)));
  b.store(s, b.mul(b.input(0), b.input(1)));
  b.endIf();
  b.store(s + 1, b.add(b.load(s), b.constant(0.5)));
  p.result = b.sub(b.constant(1), b.sq(b.input(2)));
  const int n = 333;
  Points pts = randomPoints(n);
  BatchEvaluator be(p);
  PointEvaluator pe(p);
  std::vector<float> out(n), s1(n, -9.f), s2(n, -9.f);
  float* attrs[2] = {s1.data(), s2.data()};
  be.evalWithAttrs(pts.x.data(), pts.y.data(), pts.z.data(), out.data(), attrs, n);
  for (int i = 0; i < n; ++i) {
    double x[3] = {pts.x[i], pts.y[i], pts.z[i]};
    PointResult r = pe.eval(x, {});
    ASSERT_EQ(r.status, EvalStatus::Ok);
    EXPECT_TRUE(closeF(out[i], r.value)) << i;
    EXPECT_TRUE(closeF(s1[i], r.attrs[0])) << i << ": " << s1[i] << " vs " << r.attrs[0];
    EXPECT_TRUE(closeF(s2[i], r.attrs[1])) << i;
  }
  // The value-only tape drops the attribute work but gives the same value.
  std::vector<float> out2(n);
  be.eval(pts.x.data(), pts.y.data(), pts.z.data(), out2.data(), n);
  EXPECT_EQ(out, out2);
}

TEST(BatchControl, DynamicArrayIndexPerLane) {
  Program p;
  Builder b(p);
  int arr = b.newArray("arr", 4);
  for (int i = 0; i < 4; ++i) b.store(arr + i, b.constant(10.0 * (i + 1)));
  // arr[round(|x|) + 1] = y, then read arr[round(|z|) + 1]: index differs per lane
  ValueId ix = b.add(b.unary(Op::Round, b.unary(Op::Abs, b.input(0))), b.constant(1));
  ValueId iz = b.add(b.unary(Op::Round, b.unary(Op::Abs, b.input(2))), b.constant(1));
  b.storeIndexed(arr, 4, ix, b.input(1));
  p.result = b.add(b.loadIndexed(arr, 4, iz), b.loadIndexed(arr, 4, b.constant(2)));
  EXPECT_GT(expectBatchMatchesPoint(p, randomPoints(500, 3.4f), "dynamic index"), 300);
}

}  // namespace
}  // namespace hfc::test
