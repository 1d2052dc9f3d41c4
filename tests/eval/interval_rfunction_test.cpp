// The R-functions' interval enclosures (hfc/eval/interval_math.cpp): sound for the double
// point values at every point of a box, at scales from 1e-300 to 1e200, and tight relative to
// the result, so that an R-function whose value is far below its operands' (a union of two
// values of 1e41 that is -5e21) keeps its sign.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <random>

#include "hfc/eval/hf_math.h"
#include "hfc/eval/interval_math.h"

namespace hfc {
namespace {

double rfunc(Op op, double a, double b) {
  return op == Op::ROr ? hfROr(a, b) : (op == Op::RAnd ? hfRAnd(a, b) : hfRSub(a, b));
}

TEST(IntervalRFunction, ContainsEveryPointValueAtEveryScale) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-1, 1);
  long checked = 0;
  for (double scale : {1e-300, 1e-160, 1e-140, 1e-20, 1.0, 1e20, 1e41, 1e149, 1e151, 1e200}) {
    for (int trial = 0; trial < 400; ++trial) {
      // Boxes of every width down to a point, often near cancellation (b close to -a).
      const double ca = u(rng) * scale;
      const double cb = trial % 3 == 0 ? -ca * (1 + 1e-9 * u(rng)) : u(rng) * scale;
      const double w = std::pow(10.0, -16 * std::fabs(u(rng))) * scale;
      const Interval a{ca - w * std::fabs(u(rng)), ca + w * std::fabs(u(rng))};
      const Interval b{cb - w * std::fabs(u(rng)), cb + w * std::fabs(u(rng))};
      for (Op op : {Op::ROr, Op::RAnd, Op::RSub}) {
        const Interval r = iv::pureOp(op, a, b, iv::point(0));
        for (int k = 0; k < 20; ++k) {
          const double ta = k < 4 ? (k & 1) : 0.5 + 0.5 * u(rng);
          const double tb = k < 4 ? (k >> 1 & 1) : 0.5 + 0.5 * u(rng);
          const double x = a.lo + ta * (a.hi - a.lo), y = b.lo + tb * (b.hi - b.lo);
          const double v = rfunc(op, std::clamp(x, a.lo, a.hi), std::clamp(y, b.lo, b.hi));
          if (std::isnan(v)) continue;
          ASSERT_TRUE(r.contains(v))
              << "op " << static_cast<int>(op) << " a [" << a.lo << ", " << a.hi << "] b [" << b.lo
              << ", " << b.hi << "] value " << v << " enclosure [" << r.lo << ", " << r.hi << "]";
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 200000);
}

TEST(IntervalRFunction, BoundIsRelativeToTheResult) {
  // The overflow stability case outside its solid: the sphere's term about -1e41, the slab's
  // about -5e21. Their union is about -5e21: the enclosure must stay below 0 (the bound in the
  // operands' size, about 3.5e26, made it straddle 0).
  const Interval sphere{-1.1e41, -1.0e41}, slab{-5.1e21, -4.9e21};
  const Interval r = iv::pureOp(Op::ROr, sphere, slab, iv::point(0));
  EXPECT_LT(r.hi, 0);
  EXPECT_LT(r.hi, -4e21);
  EXPECT_GT(r.lo, -6e21);
  // A point box: a few ulp wide.
  const double v = hfROr(-1e41, -5e21);
  const Interval p = iv::pureOp(Op::ROr, iv::point(-1e41), iv::point(-5e21), iv::point(0));
  EXPECT_TRUE(p.contains(v));
  EXPECT_LT(p.hi - p.lo, 32 * DBL_EPSILON * std::fabs(v));
  // Intersection and difference alike: a small positive value from large operands.
  const Interval q = iv::pureOp(Op::RAnd, iv::point(1e41), iv::point(5e21), iv::point(0));
  EXPECT_GT(q.lo, 0);
  const Interval d = iv::pureOp(Op::RSub, iv::point(1e41), iv::point(-5e21), iv::point(0));
  EXPECT_GT(d.lo, 0);
}

}  // namespace
}  // namespace hfc
