// Polynomials for the analytic method: trivariate polynomials of total degree <= 4 (a leaf of
// a CSG tree, in the point x[1..3]) and their restriction to a ray, a univariate quartic in t.
#pragma once

#include <array>
#include <string>

namespace hfc {

constexpr int kMaxPolyDegree = 4;
constexpr int kMonomials = 35;  // exponent triples (i, j, k) with i + j + k <= 4

// Index of monomial x^i y^j z^k in Poly3::c (graded order).
int monomialIndex(int i, int j, int k);
// Exponents of monomial number m.
std::array<int, 3> monomialExponents(int m);

struct Poly3 {
  std::array<double, kMonomials> c{};  // coefficient per monomial
  int degree = 0;                      // total degree actually present (after trimming zeros)

  static Poly3 constant(double v);
  static Poly3 variable(int axis);  // x (0), y (1), z (2)
  double eval(double x, double y, double z) const;
  void trim();  // recompute degree from non-zero coefficients
};

// Each returns false when the result would exceed degree 4.
bool polyAdd(const Poly3& a, const Poly3& b, double sb, Poly3& out);  // a + sb*b
bool polyMul(const Poly3& a, const Poly3& b, Poly3& out);
void polyScale(Poly3& a, double s);
// P(c + y) as a polynomial in y: the same degree, expanded about the point c.
Poly3 polyTranslate(const Poly3& p, const double c[3]);

// The restriction P(o + t d) as coefficients q[0..4] of t^0..t^4.
template <typename T>
void restrictToRay(const Poly3& p, const T o[3], const T d[3], T q[5]);

std::string printPoly(const Poly3& p);

}  // namespace hfc
