// Exact first entries of a ray o + t d into the solids of the analytic-method tests, in double:
// the near root of an axis-aligned ellipsoid, the first sign change of an implicit function by a
// fine scan and bisection, and the analytic method's own double-precision routine
// (hfc::analyticIntersect<double>, checked to 1e-6 in tests/methods) for CSG models.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

namespace frep::test {

// Entry of o + t d (t in [t0, t1]) into the solid: false on a miss.
using ClosedForm =
    std::function<bool(const double* o, const double* d, double t0, double t1, double& t)>;

// The first t in [t0, t1] where g >= 0 (inside): a 1e-3 scan, then 80 bisections.
inline bool scanRoot(const std::function<double(const double*)>& g, const double* o,
                     const double* d, double t0, double t1, double& t) {
  auto at = [&](double s) {
    const double p[3] = {o[0] + s * d[0], o[1] + s * d[1], o[2] + s * d[2]};
    return g(p);
  };
  if (at(t0) >= 0) return t = t0, true;
  double a = t0;
  for (double b = t0 + 1e-3;; b = std::min(b + 1e-3, t1)) {
    if (at(b) >= 0) {
      for (int k = 0; k < 80; ++k) {
        const double m = 0.5 * (a + b);
        (at(m) >= 0 ? b : a) = m;
      }
      t = 0.5 * (a + b);
      return true;
    }
    if (b >= t1) return false;
    a = b;
  }
}

// Entry into the ellipsoid (p - c)^T diag(w) (p - c) <= 1: its near root.
inline bool ellipsoidEntry(const double* c, const double* w, const double* o, const double* d,
                           double& t) {
  double A = 0, B = 0, C = -1;
  for (int k = 0; k < 3; ++k) {
    const double q = o[k] - c[k];
    A += w[k] * d[k] * d[k], B += w[k] * q * d[k], C += w[k] * q * q;
  }
  const double disc = B * B - A * C;
  if (disc < 0) return false;
  const double s = -B - std::copysign(std::sqrt(disc), B);  // no cancellation
  double r1 = C / s, r2 = s / A;
  if (r1 > r2) std::swap(r1, r2);
  t = r1;
  return true;
}

// Where a ray leaves the sphere |p - c| = r (its far root): false on a miss.
inline bool sphereExit(const double* c, double r, const double* o, const double* d, double& t) {
  const double q[3] = {o[0] - c[0], o[1] - c[1], o[2] - c[2]};
  const double b = q[0] * d[0] + q[1] * d[1] + q[2] * d[2];
  const double cc = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] - r * r;
  const double disc = b * b - cc;
  if (disc < 0) return false;
  const double s = -b - std::copysign(std::sqrt(disc), b);
  t = std::max(cc / s, s);
  return true;
}

}  // namespace frep::test
