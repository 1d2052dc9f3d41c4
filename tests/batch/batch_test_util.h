// Helpers for the batch evaluator tests: random point sets (with exact ties, integers and
// halves mixed in) and a comparison of BatchEvaluator against the double PointEvaluator.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "hfc/batch/batch_evaluator.h"
#include "hfc/eval/evaluators.h"
#include "hfc/ir/ir.h"

namespace hfc::test {

struct Points {
  std::vector<float> x, y, z;
  int n() const { return static_cast<int>(x.size()); }
};

// n points in [-r, r]^3; some with y == x, integer or half-integer coordinates, or zeros.
inline Points randomPoints(int n, float r = 3.f, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-r, r);
  Points p;
  for (int i = 0; i < n; ++i) {
    float x = u(rng), y = u(rng), z = u(rng);
    switch (i % 11) {
      case 3: y = x; break;
      case 5:
        x = std::round(x);
        y = std::round(y);
        break;
      case 7: x = std::floor(x) + 0.5f; break;
      case 9: x = 0.f; break;
      default: break;
    }
    p.x.push_back(x);
    p.y.push_back(y);
    p.z.push_back(z);
  }
  return p;
}

inline bool closeF(double got, double want, double rel = 1e-4, double abs = 1e-5) {
  if (std::isnan(want)) return std::isnan(got);
  if (std::isinf(want)) return got == want || std::fabs(got) > 1e30;
  return std::fabs(got - want) <= abs + rel * std::fabs(want);
}

// Batch value at every point agrees with the point evaluator (points where point mode
// reports an error are skipped). Returns the number of points compared.
inline int expectBatchMatchesPoint(const Program& prog, const Points& pts, const std::string& what,
                                   double rel = 1e-4, double abs = 1e-5,
                                   std::vector<float> params = {}) {
  BatchEvaluator be(prog);
  if (!params.empty()) be.setParams(params);
  PointEvaluator pe(prog);
  std::vector<double> pd(params.begin(), params.end());
  std::vector<float> out(pts.n(), -7.f);
  be.eval(pts.x.data(), pts.y.data(), pts.z.data(), out.data(), pts.n());
  int compared = 0, bad = 0;
  for (int i = 0; i < pts.n(); ++i) {
    double x[3] = {pts.x[i], pts.y[i], pts.z[i]};
    PointResult r = pe.eval(x, pd);
    if (r.status != EvalStatus::Ok) continue;
    ++compared;
    if (!closeF(out[i], r.value, rel, abs) && bad++ < 5)
      ADD_FAILURE() << what << " at (" << x[0] << ", " << x[1] << ", " << x[2] << "): batch "
                    << out[i] << ", point " << r.value;
  }
  return compared;
}

}  // namespace hfc::test
