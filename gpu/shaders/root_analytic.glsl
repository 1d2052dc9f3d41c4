// The analytic method on the GPU (paper 4.1.2; the CPU twin is hfc/methods/analytic.cpp and
// solvers.h): each CSG leaf is a polynomial of degree <= 4 whose coefficients (35 per leaf, in
// hfc's graded monomial order) are the uniform hf_poly; along the ray it becomes a quartic in
// t, solved in closed form (quadratic without cancellation, Cardano with the trigonometric
// form, Ferrari), each root polished by Newton. The hit is the start of the first segment
// between sorted roots that the CSG function (hf_csg, generated per model) classifies inside.
// Needs from the model code (hfc::emitAnalyticGlsl, unrolled per model): HF_LEAVES,
// HF_MAX_ROOTS (root slots: one per unit of each leaf's degree), hf_poly,
// hf_restrict, hf_leaf_roots (degree <= 2 leaves through leafRoots2, others solvePoly),
// hf_csg_at, and HF_NO_ROOT (the value of an empty root slot).

float polyEval(float q[5], int deg, float t) {
  float v = q[deg];
  for (int k = deg - 1; k >= 0; --k) v = v * t + q[k];
  return v;
}

float polyPolish(float q[5], int deg, float t) {
  for (int s = 0; s < 2; ++s) {
    float v = q[deg], dv = 0.0;
    for (int k = deg - 1; k >= 0; --k) {
      dv = dv * t + v;
      v = v * t + q[k];
    }
    if (dv == 0.0) break;
    float nt = t - v / dv;
    if (isnan(nt) || isinf(nt) || abs(polyEval(q, deg, nt)) > abs(v)) break;
    t = nt;
  }
  return t;
}

// Roots of c + b t + a t^2.
int solveQuadratic(float a, float b, float c, out float r0, out float r1) {
  r0 = 0.0;
  r1 = 0.0;
  if (a == 0.0) {
    if (b == 0.0) return 0;
    r0 = -c / b;
    return 1;
  }
  float disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return 0;
  float sq = sqrt(disc);
  float qq = -0.5 * (b + (b >= 0.0 ? sq : -sq));
  if (qq == 0.0) return 1;
  r0 = qq / a;
  r1 = c / qq;
  return 2;
}


// Roots of t^3 + A t^2 + B t + C.
int solveCubicMonic(float A, float B, float C, out float r[3]) {
  float Q = (A * A - 3.0 * B) / 9.0;
  float R = (2.0 * A * A * A - 9.0 * A * B + 27.0 * C) / 54.0;
  float Q3 = Q * Q * Q;
  r[0] = 0.0; r[1] = 0.0; r[2] = 0.0;
  if (R * R < Q3) {
    float th = acos(clamp(R / sqrt(Q3), -1.0, 1.0));
    float m = -2.0 * sqrt(Q);
    r[0] = m * cos(th / 3.0) - A / 3.0;
    r[1] = m * cos(th / 3.0 + 2.0943951) - A / 3.0;
    r[2] = m * cos(th / 3.0 - 2.0943951) - A / 3.0;
    return 3;
  }
  float Aa = -sign(R) * pow(abs(R) + sqrt(R * R - Q3), 1.0 / 3.0);
  float Bb = Aa != 0.0 ? Q / Aa : 0.0;
  r[0] = (Aa + Bb) - A / 3.0;
  return 1;
}

// Real roots of q[0] + ... + q[deg] t^deg; returns the count (<= 4).
int solvePoly(float qin[5], int deg, out float roots[4]) {
  float q[5] = qin;
  roots[0] = 0.0; roots[1] = 0.0; roots[2] = 0.0; roots[3] = 0.0;
  float scaleMax = 0.0;
  for (int k = 0; k <= deg; ++k) scaleMax = max(scaleMax, abs(q[k]));
  if (scaleMax == 0.0) return 0;
  while (deg > 0 && abs(q[deg]) <= 1e-6 * scaleMax) --deg;
  int n = 0;
  if (deg <= 0) return 0;
  if (deg == 1) {
    roots[0] = -q[0] / q[1];
    return 1;
  }
  if (deg == 2) {
    n = solveQuadratic(q[2], q[1], q[0], roots[0], roots[1]);
  } else if (deg == 3) {
    float r[3];
    n = solveCubicMonic(q[2] / q[3], q[1] / q[3], q[0] / q[3], r);
    roots[0] = r[0]; roots[1] = r[1]; roots[2] = r[2];
  } else {
    float A = q[3] / q[4], B = q[2] / q[4], C = q[1] / q[4], D = q[0] / q[4];
    float A2 = A * A;
    float p = B - 0.375 * A2;
    float qq = C - 0.5 * A * B + 0.125 * A2 * A;
    float rr = D - 0.25 * A * C + 0.0625 * A2 * B - (3.0 / 256.0) * A2 * A2;
    float shift = -0.25 * A;
    float y[4] = float[4](0.0, 0.0, 0.0, 0.0);
    int m = 0;
    if (abs(qq) <= 1e-6 * max(1.0, max(abs(p), abs(rr)))) {
      float z0, z1;
      int nz = solveQuadratic(1.0, p, rr, z0, z1);
      if (nz > 0 && z0 >= 0.0) { y[m++] = sqrt(z0); y[m++] = -sqrt(z0); }
      if (nz > 1 && z1 >= 0.0) { y[m++] = sqrt(z1); y[m++] = -sqrt(z1); }
    } else {
      float u[3];
      int nu = solveCubicMonic(2.0 * p, p * p - 4.0 * rr, -qq * qq, u);
      float uu = u[0];
      if (nu > 1) uu = max(uu, u[1]);
      if (nu > 2) uu = max(uu, u[2]);
      float rc[5] = float[5](-qq * qq, p * p - 4.0 * rr, 2.0 * p, 1.0, 0.0);
      uu = max(polyPolish(rc, 3, uu), 0.0);
      float s = sqrt(uu);
      if (s > 0.0) {
        float k1 = 0.5 * (p + uu - qq / s), k2 = 0.5 * (p + uu + qq / s);
        float a0, a1, b0, b1;
        int na = solveQuadratic(1.0, s, k1, a0, a1);
        int nb = solveQuadratic(1.0, -s, k2, b0, b1);
        if (na > 0) y[m++] = a0;
        if (na > 1) y[m++] = a1;
        if (nb > 0) y[m++] = b0;
        if (nb > 1) y[m++] = b1;
      }
    }
    for (int i = 0; i < m; ++i) roots[i] = y[i] + shift;
    n = m;
  }
  for (int i = 0; i < n; ++i) roots[i] = polyPolish(q, deg, roots[i]);
  return n;
}

// solvePoly's two Newton steps on a quadratic, without arrays or branches: a step is kept
// while each one lowers the residual (as polyPolish, whose loop stops at the first that
// does not).
float polish2(float a0, float a1, float a2, float t) {
  bool live = true;
  for (int s = 0; s < 2; ++s) {
    float v = a2, dv = 0.0;
    dv = dv * t + v;
    v = v * t + a1;
    dv = dv * t + v;
    v = v * t + a0;
    float nt = t - v / dv;
    live = live && dv != 0.0 && !isnan(nt) && !isinf(nt) &&
           !(abs((a2 * nt + a1) * nt + a0) > abs(v));
    t = live ? nt : t;
  }
  return t;
}

// solvePoly for a leaf of degree <= 2, a0 + a1 s + a2 s^2 (the degree lowered where the
// leading coefficients are negligible), without arrays or branches (a chain of branchy
// solvers made llvmpipe's shader compile take minutes): its roots in (lo, hi) in r0 and r1
// (HF_NO_ROOT where there is none), their number added to count.
void leafRoots2(float a0, float a1, float a2, int deg, float lo, float hi, out float r0,
                out float r1, inout int count) {
  float scaleMax = max(abs(a0), max(deg >= 1 ? abs(a1) : 0.0, deg >= 2 ? abs(a2) : 0.0));
  int e = deg;
  e = e == 2 && abs(a2) <= 1e-6 * scaleMax ? 1 : e;
  e = e == 1 && abs(a1) <= 1e-6 * scaleMax ? 0 : e;
  e = scaleMax == 0.0 ? 0 : e;
  float disc = a1 * a1 - 4.0 * a2 * a0;
  float sq = sqrt(max(disc, 0.0));
  float qq = -0.5 * (a1 + (a1 >= 0.0 ? sq : -sq));
  int nq = disc < 0.0 ? 0 : (qq == 0.0 ? 1 : 2);
  float x0 = polish2(a0, a1, a2, qq == 0.0 ? 0.0 : qq / a2);
  float x1 = polish2(a0, a1, a2, a0 / qq);
  int n = e == 1 ? 1 : (e == 2 ? nq : 0);
  float first = e == 1 ? -a0 / a1 : x0;  // the linear root is not polished, as solvePoly
  bool keep0 = n >= 1 && first > lo && first < hi;
  bool keep1 = n >= 2 && x1 > lo && x1 < hi;
  r0 = keep0 ? first : HF_NO_ROOT;
  r1 = keep1 ? x1 : HF_NO_ROOT;
  count += (keep0 ? 1 : 0) + (keep1 ? 1 : 0);
}

// Nearest sign change of the CSG function along o + t d in [t0, t1] (entering; or leaving
// when seekExit). The leaves are expanded about the model's centre HF_CENTRE, and s = t - tm
// counts from the ray's point nearest it (clamped to the range): small coefficients and a
// small offset, so float keeps a far or tiny model's digits (as analyticIntersect). The segments are taken in order by finding, each round, the nearest root slot
// beyond the last one: the same segments as sorting the roots, with every array index a
// constant once the loops are unrolled (no scratch memory on llvmpipe, no local memory on a
// GPU).
bool analyticHit(vec3 o, vec3 d, float t0, float t1, bool seekExit, out float t, out int nroots) {
  vec3 oc = o - HF_CENTRE;
  float tm = min(max(-(oc.x * d.x + oc.y * d.y + oc.z * d.z), t0), t1);
  vec3 o0 = oc + tm * d;
  float lo = t0 - tm, hi = t1 - tm;
  float q[HF_LEAVES * 5];
  hf_restrict(o0, d, q);
  float roots[HF_MAX_ROOTS];
  nroots = hf_leaf_roots(q, lo, hi, roots);
  float segStart = lo;
  // (a loop without a trip count the compiler could unroll: unrolled, every round repeats
  // the CSG function and the scan, and llvmpipe's shader compile took minutes; it ends,
  // since each round either stops or moves segStart to a larger root)
  for (;;) {
    float segEnd = hi;
    for (int r = 0; r < HF_MAX_ROOTS; ++r)
      if (roots[r] > segStart && roots[r] < segEnd) segEnd = roots[r];
    bool inside = hf_csg_at(q, 0.5 * (segStart + segEnd)) > 0.0;
    if (inside != seekExit) {
      t = segStart == lo ? t0 : tm + segStart;
      return true;
    }
    if (segEnd == hi) break;
    segStart = segEnd;
  }
  t = -1.0;
  return false;
}
