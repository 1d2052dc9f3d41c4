// AnalyticPacket's inner loops (analytic_packet.h): analyticIntersect<float> for 16 rays at
// once, each loop running over the lanes so that the compiler turns it into vector
// instructions, each expression the one the scalar routine (analytic.cpp, solvers.h)
// evaluates, in the same order. Included by one file per instruction set
// (analytic_packet_avx512.cpp, ...), each built without floating-point contraction, so every
// variant gives the scalar routine's hits bit for bit. No standard-library templates here:
// a template instantiated under different instruction-set flags would break the one
// definition rule.
#pragma once

#include <cmath>

#include "hfc/methods/solvers.h"

namespace hfc::analytic_packet {

constexpr int kLanes = 16;

// A loop over the 16 lanes, kept a loop (not unrolled into 16 scalar copies before the
// vectoriser sees it: GCC fully unrolls short loops nested in others first, and the copies
// of a select then stay scalar).
#define FREP_FOR_LANES(j) _Pragma("GCC unroll 1") for (int j = 0; j < kLanes; ++j)
constexpr int kMaxLeaves = 64;  // kAnalyticStackLeaves: larger trees take the scalar routine
constexpr int kMaxStack = 64;   // the CSG stack depth recogniseAnalytic allows

// One non-zero monomial c x^ex y^ey z^ez of a leaf (c rounded to float, as the scalar does).
struct Term {
  float c;
  int ex, ey, ez;
};

// The AnalyticModel flattened into plain arrays.
struct Model {
  int leaves = 0, maxDegree = 0, postfixLen = 0;
  const int* degree;     // per leaf
  const int* termBegin;  // leaf i's terms: terms[termBegin[i] .. termBegin[i + 1])
  const Term* terms;
  const int* op;      // postfix, CsgOp values
  const int* leafOf;  // postfix: the leaf of a Leaf node
  // Leaves of degree 3 and 4 are solved lane by lane by solve::solvePolynomial<float>, built
  // in the generic file (analytic_packet.cpp).
  int (*solveScalar)(const float* q, int deg, float* roots);
  float centre[3] = {0, 0, 0};  // the point the terms are expanded about (rayCentre)
};

struct Lanes {
  float ox[kLanes], oy[kLanes], oz[kLanes], dx[kLanes], dy[kLanes], dz[kLanes];
  float t0[kLanes], t1[kLanes];
  int hit[kLanes], roots[kLanes];
  float t[kLanes];
};

static inline float maxf(float a, float b) { return a < b ? b : a; }  // std::max
static inline float minf(float a, float b) { return b < a ? b : a; }  // std::min

// The restricted leaves q[i][k] (coefficient of s^k, s = t - tm) of every lane.
struct Restricted {
  float q[kMaxLeaves][5][kLanes];
};

// The ray's point nearest the model's centre, tm (clamped to [t0, t1]), and the offset of
// that point from the centre, o0, as analyticIntersect computes them.
static inline void nearestPoints(const Model& m, const Lanes& L, float* __restrict tm,
                                 float (*__restrict o0)[kLanes]) {
  FREP_FOR_LANES(j) {
    const float ox = L.ox[j] - m.centre[0], oy = L.oy[j] - m.centre[1], oz = L.oz[j] - m.centre[2];
    const float t = minf(maxf(-(ox * L.dx[j] + oy * L.dy[j] + oz * L.dz[j]), L.t0[j]), L.t1[j]);
    tm[j] = t;
    o0[0][j] = ox + t * L.dx[j];
    o0[1][j] = oy + t * L.dy[j];
    o0[2][j] = oz + t * L.dz[j];
  }
}

// restrictSparse for every leaf, from the powers of (o0 + s d) per axis.
static inline void restrictLeaves(const Model& m, const Lanes& L, const float (*o0)[kLanes],
                                  Restricted& R) {
  float d[3][kLanes];
  FREP_FOR_LANES(j) d[0][j] = L.dx[j], d[1][j] = L.dy[j], d[2][j] = L.dz[j];
  // pw[ax][e][k]: coefficient of s^k in (o0 + s d)^e; entries e, k <= maxDegree are read
  float pw[3][5][5][kLanes];
  for (int ax = 0; ax < 3; ++ax)
    for (int e = 0; e <= m.maxDegree; ++e)
      for (int k = 0; k <= m.maxDegree; ++k) FREP_FOR_LANES(j) pw[ax][e][k][j] = 0.0f;
  for (int ax = 0; ax < 3; ++ax) {
    FREP_FOR_LANES(j) pw[ax][0][0][j] = 1.0f;
    for (int e = 1; e <= m.maxDegree; ++e)
      for (int k = 0; k <= e; ++k) FREP_FOR_LANES(j)
    pw[ax][e][k][j] =
        o0[ax][j] * pw[ax][e - 1][k][j] + (k > 0 ? d[ax][j] * pw[ax][e - 1][k - 1][j] : 0.0f);
  }
  for (int i = 0; i < m.leaves; ++i) {
    float(*q)[kLanes] = R.q[i];
    for (int k = 0; k < 5; ++k) FREP_FOR_LANES(j) q[k][j] = 0.0f;
    for (int ti = m.termBegin[i]; ti < m.termBegin[i + 1]; ++ti) {
      const Term term = m.terms[ti];
      if ((term.ex > 0) + (term.ey > 0) + (term.ez > 0) <= 1) {
        // a power of one axis (or the constant): the general loops below multiply by
        // pw[..][0][0] = 1 and add to zeros, which changes at most the sign of a zero
        // coefficient, and no outcome depends on that (the packet test checks it)
        const int ax = term.ex > 0 ? 0 : (term.ey > 0 ? 1 : 2);
        const int e = term.ex + term.ey + term.ez;
        for (int k = 0; k <= e; ++k) FREP_FOR_LANES(j) q[k][j] += term.c * pw[ax][e][k][j];
        continue;
      }
      float xy[5][kLanes];
      for (int ab = 0; ab <= term.ex + term.ey; ++ab) FREP_FOR_LANES(j) xy[ab][j] = 0.0f;
      for (int a = 0; a <= term.ex; ++a)
        for (int b = 0; b <= term.ey; ++b)
          FREP_FOR_LANES(j) xy[a + b][j] += pw[0][term.ex][a][j] * pw[1][term.ey][b][j];
      for (int ab = 0; ab <= term.ex + term.ey; ++ab)
        for (int cz = 0; cz <= term.ez; ++cz)
          FREP_FOR_LANES(j) q[ab + cz][j] += term.c * xy[ab][j] * pw[2][term.ez][cz][j];
    }
  }
}

// solvePolynomial<float> for a leaf of degree 2 (its degree lowered per lane where the
// leading coefficients are negligible): the roots in (lo, hi) into r0/r1 (INFINITY where
// there is none), their number added to count. Each loop body is straight-line code over
// the lanes, so that each becomes vector instructions.
static inline void solveQuadratic(const float (*__restrict q)[kLanes], const float* __restrict lo,
                                  const float* __restrict hi, float* __restrict r0,
                                  float* __restrict r1, int* __restrict count) {
  float a0[kLanes], a1[kLanes], a2[kLanes], x[2][kLanes];
  int n[kLanes], linear[kLanes];
  FREP_FOR_LANES(j) {
    a0[j] = q[0][j], a1[j] = q[1][j], a2[j] = q[2][j];
    float scaleMax = 0.0f;
    scaleMax = maxf(scaleMax, std::fabs(a0[j]));
    scaleMax = maxf(scaleMax, std::fabs(a1[j]));
    scaleMax = maxf(scaleMax, std::fabs(a2[j]));
    int e = 2;
    e = std::fabs(a2[j]) <= 1e-6f * scaleMax ? 1 : e;
    e = e == 1 && std::fabs(a1[j]) <= 1e-6f * scaleMax ? 0 : e;
    e = scaleMax == 0.0f ? 0 : e;
    // quadratic (a2 != 0 where e == 2), as solve::quadratic
    const float disc = a1[j] * a1[j] - 4.0f * a2[j] * a0[j];
    const float sq = std::sqrt(disc < 0.0f ? 0.0f : disc);
    const float qq = -0.5f * (a1[j] + (a1[j] >= 0.0f ? sq : -sq));
    const int nq = disc < 0.0f ? 0 : (qq == 0.0f ? 1 : 2);
    x[0][j] = qq == 0.0f ? 0.0f : qq / a2[j];
    x[1][j] = a0[j] / qq;
    n[j] = e == 1 ? 1 : (e == 2 ? nq : 0);
    linear[j] = e == 1 ? 1 : 0;
  }
  // solve::polish, two steps, on each root of the quadratic (when some lane has one)
  int anyQuadratic = 0;
  FREP_FOR_LANES(j) anyQuadratic |= n[j] > 0 && !linear[j] ? 1 : 0;
  for (int r = 0; r < 2 * anyQuadratic; ++r) {
    int live[kLanes];
    FREP_FOR_LANES(j) live[j] = 1;
    for (int s = 0; s < 2; ++s) FREP_FOR_LANES(j) {
        const float t = x[r][j];
        float v = a2[j], dv = 0.0f;
        dv = dv * t + v;
        v = v * t + a1[j];
        dv = dv * t + v;
        v = v * t + a0[j];
        const float nt = t - v / dv;
        const float hn = (a2[j] * nt + a1[j]) * nt + a0[j];
        const int step = live[j] & (dv != 0.0f ? 1 : 0) & (std::fabs(nt) < INFINITY ? 1 : 0) &
                         (std::fabs(hn) <= std::fabs(v) ? 1 : 0);
        x[r][j] = step ? nt : t;
        live[j] = step;
      }
  }
  FREP_FOR_LANES(j) {
    // linear: one root, not polished
    const float first = linear[j] ? -a0[j] / a1[j] : x[0][j];
    const int keep0 = (n[j] >= 1 ? 1 : 0) & (first > lo[j] ? 1 : 0) & (first < hi[j] ? 1 : 0);
    const int keep1 = (n[j] >= 2 ? 1 : 0) & (x[1][j] > lo[j] ? 1 : 0) & (x[1][j] < hi[j] ? 1 : 0);
    r0[j] = keep0 ? first : INFINITY;
    r1[j] = keep1 ? x[1][j] : INFINITY;
    count[j] += keep0 + keep1;
  }
}

// solvePolynomial<float> for a leaf of degree 1, a0 + a1 s: its root in (lo, hi) into r0
// (INFINITY where there is none), counted into count.
static inline void solveLinear(const float (*__restrict q)[kLanes], const float* __restrict lo,
                               const float* __restrict hi, float* __restrict r0,
                               int* __restrict count) {
  FREP_FOR_LANES(j) {
    const float a0 = q[0][j], a1 = q[1][j];
    float scaleMax = 0.0f;
    scaleMax = maxf(scaleMax, std::fabs(a0));
    scaleMax = maxf(scaleMax, std::fabs(a1));
    const int root = (scaleMax == 0.0f ? 0 : 1) & (std::fabs(a1) <= 1e-6f * scaleMax ? 0 : 1);
    const float x = -a0 / a1;
    const int keep = root & (x > lo[j] ? 1 : 0) & (x < hi[j] ? 1 : 0);
    r0[j] = keep ? x : INFINITY;
    count[j] += keep;
  }
}

// One CSG operation on the top of the stack, lanes copied in and out of local arrays (which
// the compiler knows do not overlap, so the lane loop becomes vector instructions).
template <int Op>
static inline void combineTop(float (*stack)[kLanes], int& sp) {
  float a[kLanes], b[kLanes], r[kLanes];
  if (Op != 4) --sp;
  FREP_FOR_LANES(j) a[j] = stack[sp - 1][j];
  if (Op != 4) FREP_FOR_LANES(j) b[j] = stack[sp][j];
  FREP_FOR_LANES(j) {
    if (Op == 1) r[j] = maxf(a[j], b[j]);   // Or: std::max
    if (Op == 2) r[j] = minf(a[j], b[j]);   // And: std::min
    if (Op == 3) r[j] = minf(a[j], -b[j]);  // Sub: std::min(a, -b)
    if (Op == 4) r[j] = -a[j];              // Neg
  }
  FREP_FOR_LANES(j) stack[sp - 1][j] = r[j];
}

// The whole CSG function at s[j] for every lane, >= 0 inside: inside[j] = 1.
static inline void insideAt(const Model& m, const Restricted& R, const float* __restrict s,
                            int* __restrict inside) {
  float stack[kMaxStack][kLanes];
  int sp = 0;
  for (int p = 0; p < m.postfixLen; ++p) {
    switch (m.op[p]) {
      case 0: {  // Leaf: Horner at its declared degree
        const int i = m.leafOf[p], deg = m.degree[i];
        const float(*q)[kLanes] = R.q[i];
        // solve::hornerSigned, lane by lane in the same order (0 within the rounding bound)
        float v[kLanes], b[kLanes];
        FREP_FOR_LANES(j) v[j] = q[deg][j], b[j] = std::fabs(q[deg][j]);
        for (int k = deg - 1; k >= 0; --k) FREP_FOR_LANES(j)
        v[j] = v[j] * s[j] + q[k][j], b[j] = b[j] * std::fabs(s[j]) + std::fabs(q[k][j]);
        const float noise = hfc::solve::signNoise<float>(deg);
        FREP_FOR_LANES(j) stack[sp][j] = std::fabs(v[j]) <= noise * b[j] ? 0.0f : v[j];
        ++sp;
        break;
      }
      case 1: combineTop<1>(stack, sp); break;
      case 2: combineTop<2>(stack, sp); break;
      case 3: combineTop<3>(stack, sp); break;
      case 4: combineTop<4>(stack, sp); break;
    }
  }
  FREP_FOR_LANES(j) inside[j] = stack[0][j] > 0.0f ? 1 : 0;
}

// analyticIntersect<float> for every lane: the leaves' roots in (lo, hi) = [t0, t1] - tm,
// then the segments between consecutive distinct roots in order, the first whose midpoint has
// the sought side giving the hit at its start.
static inline void intersectLanes(const Model& m, Lanes& io, bool seekExit) {
  Lanes L = io;
  Restricted R;
  float tm[kLanes], o0[3][kLanes];
  nearestPoints(m, L, tm, o0);
  restrictLeaves(m, L, o0, R);
  float lo[kLanes], hi[kLanes];
  FREP_FOR_LANES(j) lo[j] = L.t0[j] - tm[j], hi[j] = L.t1[j] - tm[j], L.roots[j] = 0;
  float roots[4 * kMaxLeaves][kLanes];
  int slots = 0;
  for (int i = 0; i < m.leaves; ++i) {
    const int deg = m.degree[i];
    if (deg <= 0) continue;
    if (deg == 1) {
      solveLinear(R.q[i], lo, hi, roots[slots], L.roots);
      slots += 1;
      continue;
    }
    if (deg == 2) {
      solveQuadratic(R.q[i], lo, hi, roots[slots], roots[slots + 1], L.roots);
      slots += 2;
      continue;
    }
    FREP_FOR_LANES(j) {
      float qj[5] = {0, 0, 0, 0, 0}, r[4];
      for (int k = 0; k <= deg; ++k) qj[k] = R.q[i][k][j];
      const int n = m.solveScalar(qj, deg, r);
      for (int k = 0; k < deg; ++k) {
        const bool keep = k < n && r[k] > lo[j] && r[k] < hi[j];
        roots[slots + k][j] = keep ? r[k] : INFINITY;
        L.roots[j] += keep ? 1 : 0;
      }
    }
    slots += deg;
  }
  float segStart[kLanes], segEnd[kLanes], mid[kLanes];
  int done[kLanes], inside[kLanes];
  FREP_FOR_LANES(j) segStart[j] = lo[j], done[j] = 0, L.hit[j] = 0, L.t[j] = 0.0f;
  const int want = seekExit ? 0 : 1;
  for (int round = 0; round <= slots; ++round) {
    FREP_FOR_LANES(j) segEnd[j] = hi[j];
    for (int r = 0; r < slots; ++r) FREP_FOR_LANES(j) {
        const float v = roots[r][j];
        const int take = (v > segStart[j] ? 1 : 0) & (v < segEnd[j] ? 1 : 0);
        segEnd[j] = take ? v : segEnd[j];
      }
    FREP_FOR_LANES(j) mid[j] = 0.5f * (segStart[j] + segEnd[j]);
    insideAt(m, R, mid, inside);
    int open = 0;
    FREP_FOR_LANES(j) {
      const int found = (done[j] ^ 1) & (inside[j] == want ? 1 : 0);
      L.hit[j] |= found;
      const float t = segStart[j] == lo[j] ? L.t0[j] : tm[j] + segStart[j];
      L.t[j] = found ? t : L.t[j];
      const int last = segEnd[j] == hi[j] ? 1 : 0;
      done[j] |= found | last;
      segStart[j] = segEnd[j];
      open += done[j] ^ 1;
    }
    if (open == 0) break;
  }
  io = L;
}

// The variants (analytic_packet_avx512.cpp, analytic_packet_avx2.cpp, analytic_packet.cpp).
void intersectAvx512(const Model& m, Lanes& lanes, bool seekExit);
void intersectAvx2(const Model& m, Lanes& lanes, bool seekExit);
void intersectGeneric(const Model& m, Lanes& lanes, bool seekExit);

}  // namespace hfc::analytic_packet
