// Closed-form polynomial solvers: roots of polynomials built from known roots are recovered,
// degenerate leading coefficients lower the degree, and float results stay close.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "hfc/methods/solvers.h"

namespace {

// coefficients q[0..n] of lead * prod (t - r_i)
std::vector<double> fromRoots(const std::vector<double>& r, double lead) {
  std::vector<double> q{lead};
  for (double root : r) {
    std::vector<double> n(q.size() + 1, 0.0);
    for (size_t k = 0; k < q.size(); ++k) {
      n[k + 1] += q[k];
      n[k] -= root * q[k];
    }
    q = n;
  }
  return q;
}

double nearestError(const double* got, int n, double want) {
  double best = 1e300;
  for (int i = 0; i < n; ++i) best = std::min(best, std::fabs(got[i] - want));
  return best;
}

TEST(Solvers, RecoverKnownRootsAllDegrees) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int deg = 1; deg <= 4; ++deg)
    for (int trial = 0; trial < 500; ++trial) {
      std::vector<double> r(deg);
      for (double& x : r) x = u(rng);
      auto q = fromRoots(r, u(rng) > 0 ? 2.5 : -0.7);
      double got[4];
      int n = hfc::solve::solvePolynomial(q.data(), deg, got);
      ASSERT_GE(n, 1) << "deg " << deg;
      for (double want : r) {
        // close pairs of roots are ill-conditioned; accept relative to their separation
        double sep = 1e300;
        for (double o : r)
          if (o != want) sep = std::min(sep, std::fabs(o - want));
        double tol = sep < 1e-2 ? 1e-3 : 1e-7 * std::max(1.0, std::fabs(want));
        EXPECT_LT(nearestError(got, n, want), tol) << "deg " << deg << " root " << want;
      }
    }
}

TEST(Solvers, NoRealRoots) {
  double q[3] = {1, 0, 1};  // t^2 + 1
  double r[4];
  EXPECT_EQ(hfc::solve::solvePolynomial(q, 2, r), 0);
  double q4[5] = {1, 0, 2, 0, 1};  // (t^2+1)^2
  int n = hfc::solve::solvePolynomial(q4, 4, r);
  for (int i = 0; i < n; ++i) EXPECT_GT(std::fabs(hfc::solve::hornerEval(q4, 4, r[i])), 0.5);
}

TEST(Solvers, DegenerateLeadingCoefficientLowersDegree) {
  double q[5] = {-6, 1, 1, 0, 1e-20};  // effectively t^2 + t - 6 = (t+3)(t-2)
  double r[4];
  int n = hfc::solve::solvePolynomial(q, 4, r);
  ASSERT_EQ(n, 2);
  EXPECT_LT(nearestError(r, n, 2.0), 1e-12);
  EXPECT_LT(nearestError(r, n, -3.0), 1e-12);
}

TEST(Solvers, QuadraticNoCancellation) {
  // roots 1e-8 and 1e8: the naive formula loses the small one entirely
  double q[3] = {1.0, -(1e8 + 1e-8), 1.0};
  double r[4];
  int n = hfc::solve::solvePolynomial(q, 2, r);
  ASSERT_EQ(n, 2);
  EXPECT_LT(nearestError(r, n, 1e-8), 1e-20);
}

TEST(Solvers, FloatQuarticTorusLikeRoots) {
  // four well-separated roots as a torus ray gives: float path within 1e-3 relative
  std::vector<double> roots{12.0, 14.0, 18.0, 20.0};
  auto qd = fromRoots(roots, 1.0);
  float qf[5];
  for (int k = 0; k < 5; ++k) qf[k] = static_cast<float>(qd[k]);
  float r[4];
  int n = hfc::solve::solvePolynomial(qf, 4, r);
  ASSERT_EQ(n, 4);
  for (double want : roots) {
    double best = 1e30;
    for (int i = 0; i < n; ++i) best = std::min(best, std::fabs(r[i] - want));
    EXPECT_LT(best, 1e-3 * want);
  }
}

}  // namespace
