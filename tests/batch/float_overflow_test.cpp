// Float overflow in the batch evaluator (docs/ray_methods.md, "Float overflow"): where an
// intermediate value leaves float's range, the float batch value may have no finite value
// although the double one is moderate; hfc::mayLeaveFloatRange says so over the point's box,
// which is what the search's double re-evaluation and fuzz_batch_diff's comparison rest on.
// The model is the one fuzz_batch_diff found: a cup with a leg cone of x^20.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hfc/batch/batch_evaluator.h"
#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"
#include "hfc/methods/float_range.h"

namespace hfc {
namespace {

const char* kModel = R"(cup(x[3], a[1])
{
  array c[3];
  c = [0, 3.5, 0];
  bowl = (hfSphere(x, c, 5.76) \ hfSphere(x, c, 5.56)) \ x[2];
  cone0 = 0.0625*(x[2] - 5.4)^2 - x[1]^20 - x[3]^2;
  cone1 = 0.0621*(x[2] - 4.2)^2 - x[1]^2 - x[3]^1;
  slab = (-x[2] - 1.95) & (x[2] + 2.6);
  leg = (cone0 & slab) \ cone1;
  cup = bowl | leg;
}
)";

TEST(FloatOverflow, BatchValueHasNoFiniteValueOnlyWhereTheRangeCheckSaysSo) {
  CompiledModel cm = compileSource(kModel, "cup_x20.hf");
  ASSERT_TRUE(cm.ok);
  BatchEvaluator be(cm.program);
  const std::vector<float> paramsF{0.5f};
  const std::vector<double> params{0.5};
  be.setParams(paramsF);
  PointEvaluator pe(cm.program);
  // (10, -10, 5): x^20 = 1e20, and the R-intersection squares it past float's range.
  const std::vector<std::vector<double>> points = {{10, -10, 5}, {0, 0, 0}, {0.3, -0.2, 0.1}};
  for (const auto& x : points) {
    float xs = float(x[0]), ys = float(x[1]), zs = float(x[2]), out = 0;
    be.eval(&xs, &ys, &zs, &out, 1);
    const PointResult r = pe.eval(x, params);
    ASSERT_EQ(r.status, EvalStatus::Ok);
    ASSERT_TRUE(std::isfinite(r.value));
    const bool leaves = mayLeaveFloatRangeNear(cm.program, x, params);
    if (x[0] == 10) {
      EXPECT_TRUE(leaves) << "the range check must see the overflow at (10, -10, 5)";
      EXPECT_FALSE(std::isfinite(out)) << "float: 1e20 squared is inf";
    } else {
      EXPECT_FALSE(leaves) << x[0] << " " << x[1] << " " << x[2];
      EXPECT_NEAR(out, r.value, 1e-4 * std::max(1.0, std::fabs(r.value)));
    }
  }
}

}  // namespace
}  // namespace hfc
