// Closed-form real roots of polynomials of degree <= 4, for the analytic ray method:
// linear; quadratic without cancellation; cubic by Cardano with the trigonometric form for
// three real roots; quartic by Ferrari (depressed quartic + resolvent cubic). Every root is
// polished by Newton steps on the input polynomial; a negligible leading coefficient lowers
// the degree. Templates so the CPU can run them in double and in float (the GPU's precision);
// gpu/shaders/root_analytic.glsl is the GLSL transcription of the float path.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace hfc::solve {

template <typename T>
T hornerEval(const T* q, int deg, T t) {  // q[0] + q[1] t + ... + q[deg] t^deg
  T v = q[deg];
  for (int k = deg - 1; k >= 0; --k) v = v * t + q[k];
  return v;
}

// The relative rounding bound below which a leaf's value has no trusted sign: Horner's error
// is at most about 2 deg eps times sum |q_k| |t|^k; twice that, so a leaf at a double root (a
// zero touched without a sign change) reads 0, never noise of either sign.
template <typename T>
constexpr T signNoise(int deg) {
  return T(4 * (deg + 1)) * std::numeric_limits<T>::epsilon();
}

// hornerEval, but 0 where the value is within its rounding bound (docs/ray_methods.md: the
// segment classification of the analytic method).
template <typename T>
T hornerSigned(const T* q, int deg, T t) {
  T v = q[deg], b = std::fabs(q[deg]);
  const T at = std::fabs(t);
  for (int k = deg - 1; k >= 0; --k) v = v * t + q[k], b = b * at + std::fabs(q[k]);
  return std::fabs(v) <= signNoise<T>(deg) * b ? T(0) : v;
}

template <typename T>
T polish(const T* q, int deg, T t, int steps = 2) {
  for (int s = 0; s < steps; ++s) {
    T v = q[deg], dv = 0;
    for (int k = deg - 1; k >= 0; --k) {
      dv = dv * t + v;
      v = v * t + q[k];
    }
    if (dv == T(0)) break;
    T nt = t - v / dv;
    if (!std::isfinite(nt)) break;
    // keep the step only if it improves the residual
    if (std::fabs(hornerEval(q, deg, nt)) <= std::fabs(v))
      t = nt;
    else
      break;
  }
  return t;
}

// Roots of c + b t + a t^2 (a != 0 expected). Returns count (0..2).
template <typename T>
int quadratic(T a, T b, T c, T* r) {
  if (a == T(0)) {
    if (b == T(0)) return 0;
    r[0] = -c / b;
    return 1;
  }
  T disc = b * b - T(4) * a * c;
  if (disc < T(0)) return 0;
  T sq = std::sqrt(disc);
  T qq = T(-0.5) * (b + (b >= T(0) ? sq : -sq));
  if (qq == T(0)) {  // b == 0 and c == 0
    r[0] = 0;
    return 1;
  }
  r[0] = qq / a;
  r[1] = c / qq;
  return 2;
}

// Roots of t^3 + A t^2 + B t + C.
template <typename T>
int cubicMonic(T A, T B, T C, T* r) {
  const T third = T(1) / T(3);
  T Q = (A * A - T(3) * B) / T(9);
  T R = (T(2) * A * A * A - T(9) * A * B + T(27) * C) / T(54);
  T Q3 = Q * Q * Q;
  if (R * R < Q3) {  // three real roots: trigonometric form
    T th = std::acos(std::clamp(R / std::sqrt(Q3), T(-1), T(1)));
    T m = T(-2) * std::sqrt(Q);
    const T twoPi3 = T(2.0943951023931954923);
    r[0] = m * std::cos(th * third) - A * third;
    r[1] = m * std::cos(th * third + twoPi3) - A * third;
    r[2] = m * std::cos(th * third - twoPi3) - A * third;
    return 3;
  }
  T Aa = -std::copysign(std::cbrt(std::fabs(R) + std::sqrt(R * R - Q3)), R);
  T Bb = Aa != T(0) ? Q / Aa : T(0);
  r[0] = (Aa + Bb) - A * third;
  return 1;
}

// Real roots of q[0] + q[1] t + ... + q[deg] t^deg, deg <= 4. Returns count (<= 4).
template <typename T>
int solvePolynomial(const T* qin, int deg, T* roots) {
  T q[5] = {0, 0, 0, 0, 0};
  for (int k = 0; k <= deg; ++k) q[k] = qin[k];
  T scaleMax = 0;
  for (int k = 0; k <= deg; ++k) scaleMax = std::max(scaleMax, std::fabs(q[k]));
  if (scaleMax == T(0)) return 0;
  const T rel = sizeof(T) == 4 ? T(1e-6) : T(1e-12);
  while (deg > 0 && std::fabs(q[deg]) <= rel * scaleMax) --deg;  // degenerate leading terms
  int n = 0;
  if (deg <= 0) return 0;
  if (deg == 1) {
    roots[0] = -q[0] / q[1];
    return 1;
  }
  if (deg == 2) {
    n = quadratic(q[2], q[1], q[0], roots);
  } else if (deg == 3) {
    n = cubicMonic(q[2] / q[3], q[1] / q[3], q[0] / q[3], roots);
  } else {
    // Ferrari: t = y - A/4 gives y^4 + p y^2 + qq y + rr.
    T A = q[3] / q[4], B = q[2] / q[4], C = q[1] / q[4], D = q[0] / q[4];
    T A2 = A * A;
    T p = B - T(0.375) * A2;
    T qq = C - T(0.5) * A * B + T(0.125) * A2 * A;
    T rr = D - T(0.25) * A * C + T(0.0625) * A2 * B - T(3.0 / 256.0) * A2 * A2;
    T shift = T(-0.25) * A;
    T y[4];
    int m = 0;
    if (std::fabs(qq) <= rel * std::max({T(1), std::fabs(p), std::fabs(rr)})) {
      // biquadratic: z = y^2
      T z[2];
      int nz = quadratic(T(1), p, rr, z);
      for (int i = 0; i < nz; ++i)
        if (z[i] >= T(0)) {
          T s = std::sqrt(z[i]);
          y[m++] = s;
          y[m++] = -s;
        }
    } else {
      // resolvent cubic in u = 2 z: u^3 + 2p u^2 + (p^2 - 4 rr) u - qq^2 = 0; take its largest root
      // (> 0)
      T u[3];
      int nu = cubicMonic(T(2) * p, p * p - T(4) * rr, -qq * qq, u);
      T uu = u[0];
      for (int i = 1; i < nu; ++i) uu = std::max(uu, u[i]);
      // polish uu on the resolvent (it drives everything else)
      T rc[4] = {-qq * qq, p * p - T(4) * rr, T(2) * p, T(1)};
      uu = polish(rc, 3, uu, 2);
      if (uu <= T(0)) uu = std::max(uu, T(0));
      T s = std::sqrt(uu);
      if (s > T(0)) {
        // y^2 + s y + (p + uu - qq/s)/2 = 0 and y^2 - s y + (p + uu + qq/s)/2 = 0
        T k1 = T(0.5) * (p + uu - qq / s), k2 = T(0.5) * (p + uu + qq / s);
        m += quadratic(T(1), s, k1, y + m);
        m += quadratic(T(1), -s, k2, y + m);
      }
    }
    for (int i = 0; i < m; ++i) roots[i] = y[i] + shift;
    n = m;
  }
  for (int i = 0; i < n; ++i) roots[i] = polish(q, deg, roots[i], 2);
  return n;
}

}  // namespace hfc::solve
