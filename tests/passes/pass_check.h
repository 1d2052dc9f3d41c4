// Helpers for the pass tests: compare two programs with the point evaluator on many points
// (value bits, status and message, attributes) and count instructions by op.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "hfc/eval/evaluators.h"
#include "hfc/ir/ir.h"

namespace hfc::test {

inline int countOp(const Program& p, Op op) {
  int n = 0;
  for (const Instr& in : p.code) n += in.op == op;
  return n;
}

inline bool sameDouble(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

// Same results at `points` random points in [-range, range]^3 (and a few special points).
inline void expectSameSemantics(const Program& before, const Program& after, int points = 300,
                                double range = 3.0, unsigned seed = 1) {
  ASSERT_EQ(verifyProgram(after), "") << printProgram(after);
  PointEvaluator e0(before), e1(after);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-range, range);
  std::vector<double> params = {0.5, -1.5, 2.0};
  for (int k = 0; k < points; ++k) {
    std::vector<double> x = {u(rng), u(rng), u(rng)};
    if (k < 4) x = {double(k), double(k) - 1.5, 0.0};
    PointResult r0 = e0.eval(x, params), r1 = e1.eval(x, params);
    ASSERT_EQ(r0.status, r1.status) << "at " << x[0] << "," << x[1] << "," << x[2] << ": "
                                    << r0.error << " vs " << r1.error << "\n"
                                    << printProgram(before) << printProgram(after);
    if (r0.status != EvalStatus::Ok) continue;
    ASSERT_TRUE(sameDouble(r0.value, r1.value)) << r0.value << " vs " << r1.value << "\n"
                                                << printProgram(before) << printProgram(after);
    ASSERT_EQ(r0.attrs.size(), r1.attrs.size());
    for (size_t i = 0; i < r0.attrs.size(); ++i) ASSERT_TRUE(sameDouble(r0.attrs[i], r1.attrs[i]));
  }
}

}  // namespace hfc::test
