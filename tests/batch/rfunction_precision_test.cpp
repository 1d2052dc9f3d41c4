// R-functions of one large and one small operand in float: the batch evaluator keeps the small
// operand's digits (a union with a far-away piece whose value is -8000 must not quantise the
// near surface's f to 2^-10). Checked against the exact value in long double, on whichever
// interpreter variant runs (CTest runs this binary with each FREP_BATCH_ISA).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hfc/batch/batch_evaluator.h"
#include "tests/eval/ir_fixtures.h"

namespace hfc::test {
namespace {

long double exactR(Op op, long double a, long double b) {
  const long double r = std::sqrt(a * a + b * b);
  if (op == Op::ROr) return a + b + r;
  if (op == Op::RAnd) return a + b - r;
  return a - b - r;  // Op::RSub
}

TEST(RFunctionPrecision, LargeAndSmallOperandsKeepTheSmallOnesDigits) {
  const float bigs[] = {-8000.f, 8000.f, -3.0e5f, 3.0e5f, -1.5f, 2.5f};
  const float smalls[] = {1e-3f, -1e-3f, 3.7e-4f, -2.2e-5f, 0.25f, -0.75f, 0.f};
  std::vector<float> xs, ys, zs;
  for (float big : bigs)
    for (float small : smalls)
      for (int swap = 0; swap < 2; ++swap) {
        xs.push_back(swap ? small : big);
        ys.push_back(swap ? big : small);
        zs.push_back(0.f);
      }
  const int n = static_cast<int>(xs.size());
  for (Op op : {Op::ROr, Op::RAnd, Op::RSub}) {
    BatchEvaluator be(opProgram(op));
    std::vector<float> out(n);
    be.eval(xs.data(), ys.data(), zs.data(), out.data(), n);
    for (int i = 0; i < n; ++i) {
      const long double want = exactR(op, xs[i], ys[i]);
      // a few float roundings of the result itself, not of the larger operand
      const long double allowed = 4 * std::ldexp(1.0L, -23) * std::fabs(want) + 1e-30L;
      EXPECT_LE(std::fabs(out[i] - want), allowed)
          << opInfo(op).name << "(" << xs[i] << ", " << ys[i] << "): batch " << out[i] << ", exact "
          << static_cast<double>(want);
    }
  }
}

}  // namespace
}  // namespace hfc::test
