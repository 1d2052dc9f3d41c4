// The analytic method's model: a CSG tree (| & \ @ ~, and max/min, which have the same sign)
// whose leaves are polynomials of degree <= 4 in the point, recognised in the IR. Affine space
// maps need no special case: after lowering they are arithmetic on x that the polynomial
// expansion absorbs. hfTorus* leaves use their quartic ZeroSetHint.
//
// Along a ray each leaf is a univariate polynomial in t; the hit is the nearest root at which
// the whole CSG function changes sign (segments between sorted leaf roots have constant leaf
// signs, so classifying one point per segment is exact).
//
// Float accuracy: the ray routines expand the leaves about the model's centre (a float point
// near its quadrics' centres) and solve in s = t - tm, tm the ray's point nearest that centre
// (clamped to the range). So a model far from the origin, or a feature tiny beside its
// distance from the eye, keeps its digits: its coefficients and the ray's offset are small.
// Each leaf is also scaled by a power of two to coefficients of about 1 (the same sign and
// zero set), so a model whose values pass float's range is solved in float too.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hfc/ir/ir.h"
#include "hfc/methods/polynomial.h"

namespace hfc {

enum class CsgOp : int { Leaf = 0, Or = 1, And = 2, Sub = 3, Neg = 4 };

struct CsgNode {
  CsgOp op = CsgOp::Leaf;
  int leaf = -1;  // for Leaf
};

// A leaf's non-zero monomials, for restricting it to a ray without scanning all 35.
struct SparseTerm {
  double c;
  unsigned char e[3];
};

struct AnalyticModel {
  std::vector<Poly3> leaves;     // in the point x
  std::vector<CsgNode> postfix;  // evaluation order; the result is the last node
  int maxDegree = 0;
  // Filled by recogniseAnalytic (a hand-built model without them is solved about the origin):
  double centre[3] = {0, 0, 0};  // the expansion point: float-representable
  // per leaf, leaves[i](centre + y) in y, scaled by a power of 2 to a largest coefficient in
  // [0.5, 1)
  std::vector<Poly3> centred;
  std::vector<std::vector<SparseTerm>> sparse;  // per leaf, centred[i]'s non-zero terms
};

// The leaf i the ray routines restrict (centred when the model has them) and the point it is
// expanded about.
const Poly3& rayLeaf(const AnalyticModel& m, size_t i);
void rayCentre(const AnalyticModel& m, double c[3]);

// Leaves the ray routine handles without allocating (larger trees use the heap).
constexpr int kAnalyticStackLeaves = 64;

struct AnalyticRecognition {
  std::optional<AnalyticModel> model;
  std::string reason;  // when not analytic: the first non-polynomial part, with its .hf position
};

// params: values of a[1..M] (leaf coefficients depend on them; recompute when they change).
AnalyticRecognition recogniseAnalytic(const Program& p, std::span<const double> params);

// The CSG function's sign combination (max/min form) of leaf values v[]: >= 0 inside.
double csgCombine(const AnalyticModel& m, const double* leafValues);

struct AnalyticHit {
  bool hit = false;
  double t = 0;
  int roots = 0;  // candidate roots examined (the step count layer)
};

// Nearest sign change along o + t d in [t0, t1]: entering the solid (seekExit = false) or
// leaving it (seekExit = true, for refracted rays inside). Starts inside (resp. outside): t0.
// T = double (reference accuracy) or float (what the GPU computes).
template <typename T>
AnalyticHit analyticIntersect(const AnalyticModel& m, const T o[3], const T d[3], T t0, T t1,
                              bool seekExit = false);

}  // namespace hfc
