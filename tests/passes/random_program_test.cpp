// Randomly generated programs (expressions over inputs, parameters and slots, nested ifs,
// bounded loops, arrays, trapping ops) keep their point semantics through every pass and
// through the whole pipeline.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "hfc/passes/passes.h"
#include "pass_check.h"
#include "random_programs.h"

namespace hfc {
namespace {

TEST(RandomPrograms, EachPassPreservesSemantics) {
  using PassFn = std::function<bool(Program&)>;
  std::vector<std::pair<const char*, PassFn>> passes = {
      {"forward", forwardStores},
      {"fold", foldConstants},
      {"cse", eliminateCommonSubexpressions},
      {"dce", [](Program& p) { return eliminateDeadCode(p); }},
      {"unroll", [](Program& p) { return unrollLoops(p); }},
      {"ifconvert", [](Program& p) { return convertIfs(p); }},
      {"optimize",
       [](Program& p) {
         optimize(p);
         return true;
       }},
  };
  size_t before = 0, after = 0, okPoints = 0, allPoints = 0;
  for (unsigned seed = 1; seed <= 150; ++seed) {
    test::Gen g(seed);
    Program p0 = g.build();
    ASSERT_EQ(verifyProgram(p0), "");
    PointEvaluator ev(p0);
    for (int k = 0; k < 20; ++k) {
      std::vector<double> x = {0.3 * k - 3, 1.5 - 0.1 * k, 0.7};
      std::vector<double> a = {0.5, -1.5};
      okPoints += ev.eval(x, a).status == EvalStatus::Ok;
      ++allPoints;
    }
    for (auto& [name, fn] : passes) {
      SCOPED_TRACE(std::string(name) + " seed " + std::to_string(seed));
      Program p = p0;
      fn(p);
      test::expectSameSemantics(p0, p, 60, 3.0, seed);
      if (std::string(name) == "optimize") {
        before += p0.code.size();
        after += p.code.size();
      }
    }
  }
  EXPECT_GT(okPoints * 4, allPoints) << "too few generated programs evaluate without error";
  EXPECT_LT(after * 10, before * 8) << before << " -> " << after;  // at least 20% smaller
}

}  // namespace
}  // namespace hfc
