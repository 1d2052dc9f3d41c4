// Trivariate polynomials of degree <= 4 and their restriction to rays.
#include "hfc/methods/polynomial.h"

#include <cmath>
#include <cstdio>

namespace hfc {

namespace {
struct MonomialTable {
  std::array<std::array<int, 3>, kMonomials> exps{};
  int index[5][5][5];
  MonomialTable() {
    int m = 0;
    for (int deg = 0; deg <= kMaxPolyDegree; ++deg)
      for (int i = deg; i >= 0; --i)
        for (int j = deg - i; j >= 0; --j) {
          int k = deg - i - j;
          exps[m] = {i, j, k};
          index[i][j][k] = m++;
        }
  }
};
const MonomialTable& table() {
  static const MonomialTable t;
  return t;
}
}  // namespace

int monomialIndex(int i, int j, int k) { return table().index[i][j][k]; }
std::array<int, 3> monomialExponents(int m) { return table().exps[m]; }

Poly3 Poly3::constant(double v) {
  Poly3 p;
  p.c[0] = v;
  return p;
}

Poly3 Poly3::variable(int axis) {
  Poly3 p;
  int e[3] = {0, 0, 0};
  e[axis] = 1;
  p.c[monomialIndex(e[0], e[1], e[2])] = 1.0;
  p.degree = 1;
  return p;
}

Poly3 polyTranslate(const Poly3& p, const double c[3]) {
  // powers of (c_a + y_a) per axis, then every monomial's product of them
  Poly3 pw[3][kMaxPolyDegree + 1];
  for (int a = 0; a < 3; ++a) {
    Poly3 x = Poly3::variable(a);
    x.c[0] = c[a];
    pw[a][0] = Poly3::constant(1.0);
    for (int e = 1; e <= kMaxPolyDegree; ++e) polyMul(pw[a][e - 1], x, pw[a][e]);
  }
  Poly3 out;
  for (int m = 0; m < kMonomials; ++m) {
    if (p.c[m] == 0.0) continue;
    const auto e = monomialExponents(m);
    Poly3 xy, xyz;
    polyMul(pw[0][e[0]], pw[1][e[1]], xy);
    polyMul(xy, pw[2][e[2]], xyz);
    polyAdd(out, xyz, p.c[m], out);
  }
  out.trim();
  return out;
}

double Poly3::eval(double x, double y, double z) const {
  double px[5] = {1, x, x * x, x * x * x, x * x * x * x};
  double py[5] = {1, y, y * y, y * y * y, y * y * y * y};
  double pz[5] = {1, z, z * z, z * z * z, z * z * z * z};
  double s = 0;
  for (int m = 0; m < kMonomials; ++m) {
    if (c[m] == 0.0) continue;
    auto e = monomialExponents(m);
    s += c[m] * px[e[0]] * py[e[1]] * pz[e[2]];
  }
  return s;
}

void Poly3::trim() {
  degree = 0;
  for (int m = 0; m < kMonomials; ++m)
    if (c[m] != 0.0) {
      auto e = monomialExponents(m);
      degree = std::max(degree, e[0] + e[1] + e[2]);
    }
}

bool polyAdd(const Poly3& a, const Poly3& b, double sb, Poly3& out) {
  Poly3 r;
  for (int m = 0; m < kMonomials; ++m) r.c[m] = a.c[m] + sb * b.c[m];
  r.trim();
  out = r;
  return true;
}

bool polyMul(const Poly3& a, const Poly3& b, Poly3& out) {
  if (a.degree + b.degree > kMaxPolyDegree) return false;
  Poly3 r;
  for (int m = 0; m < kMonomials; ++m) {
    if (a.c[m] == 0.0) continue;
    auto ea = monomialExponents(m);
    for (int n = 0; n < kMonomials; ++n) {
      if (b.c[n] == 0.0) continue;
      auto eb = monomialExponents(n);
      r.c[monomialIndex(ea[0] + eb[0], ea[1] + eb[1], ea[2] + eb[2])] += a.c[m] * b.c[n];
    }
  }
  r.trim();
  out = r;
  return true;
}

void polyScale(Poly3& a, double s) {
  for (double& v : a.c) v *= s;
  a.trim();
}

template <typename T>
void restrictToRay(const Poly3& p, const T o[3], const T d[3], T q[5]) {
  // pw[axis][e][k]: coefficient of t^k in (o + t d)^e.
  T pw[3][5][5] = {};
  for (int ax = 0; ax < 3; ++ax) {
    pw[ax][0][0] = 1;
    for (int e = 1; e <= 4; ++e)
      for (int k = 0; k <= e; ++k)
        pw[ax][e][k] = o[ax] * pw[ax][e - 1][k] + (k > 0 ? d[ax] * pw[ax][e - 1][k - 1] : T(0));
  }
  for (int k = 0; k < 5; ++k) q[k] = 0;
  for (int m = 0; m < kMonomials; ++m) {
    if (p.c[m] == 0.0) continue;
    auto e = monomialExponents(m);
    // product of three univariate polynomials of degrees e0, e1, e2
    T xy[5] = {};
    for (int a = 0; a <= e[0]; ++a)
      for (int b = 0; b <= e[1]; ++b) xy[a + b] += pw[0][e[0]][a] * pw[1][e[1]][b];
    for (int ab = 0; ab <= e[0] + e[1]; ++ab)
      for (int cz = 0; cz <= e[2]; ++cz) q[ab + cz] += T(p.c[m]) * xy[ab] * pw[2][e[2]][cz];
  }
}

template void restrictToRay<double>(const Poly3&, const double*, const double*, double*);
template void restrictToRay<float>(const Poly3&, const float*, const float*, float*);

std::string printPoly(const Poly3& p) {
  std::string s;
  char buf[64];
  for (int m = 0; m < kMonomials; ++m) {
    if (p.c[m] == 0.0) continue;
    auto e = monomialExponents(m);
    std::snprintf(buf, sizeof buf, "%s%.9g", s.empty() ? "" : " + ", p.c[m]);
    s += buf;
    const char* names = "xyz";
    for (int ax = 0; ax < 3; ++ax)
      for (int r = 0; r < e[ax]; ++r) {
        s += '*';
        s += names[ax];
      }
  }
  return s.empty() ? "0" : s;
}

}  // namespace hfc
