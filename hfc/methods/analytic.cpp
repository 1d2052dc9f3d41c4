// Recognising CSG trees of degree <= 4 polynomial leaves in the IR, and intersecting rays
// with them exactly.
#include "hfc/methods/analytic.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "hfc/methods/solvers.h"

namespace hfc {

namespace {

std::string where(const Instr& in) {
  if (!in.loc.line) return "";
  return " at " + std::to_string(in.loc.line) + ":" + std::to_string(in.loc.col);
}

class Recogniser {
 public:
  Recogniser(const Program& p, std::span<const double> params) : p_(p), params_(params) {}

  AnalyticRecognition run() {
    AnalyticRecognition r;
    if (p_.hasControlFlow()) {
      r.reason = "the model uses if/while (control flow is not a CSG tree of polynomials)";
      return r;
    }
    resolveSlots();
    AnalyticModel m;
    if (!csg(p_.result, m)) {
      r.reason = reason_;
      return r;
    }
    for (const Poly3& l : m.leaves) m.maxDegree = std::max(m.maxDegree, l.degree);
    r.model = std::move(m);
    return r;
  }

 private:
  // Straight-line code: a load reads the value of the last store to its slot before it.
  void resolveSlots() {
    std::unordered_map<int, ValueId> last;
    loadSource_.assign(p_.code.size(), kNoValue);
    for (size_t i = 0; i < p_.code.size(); ++i) {
      const Instr& in = p_.code[i];
      if (in.op == Op::StoreVar) last[in.ia] = in.a;
      if (in.op == Op::LoadVar) {
        auto it = last.find(in.ia);
        loadSource_[i] = it == last.end() ? kNoValue : it->second;
      }
    }
  }

  ValueId follow(ValueId v) {
    while (v >= 0) {
      const Instr& in = p_.code[v];
      if (in.op == Op::LoadVar) {
        if (p_.slots[in.ia].role == SlotRole::X && loadSource_[v] == kNoValue) return v;
        v = loadSource_[v];
      } else if (in.op == Op::ZeroSetHint && hintMode_) {
        return v;
      } else {
        return v;
      }
    }
    return v;
  }

  bool fail(ValueId v, const std::string& what) {
    if (reason_.empty()) reason_ = what + where(p_.code[v]);
    return false;
  }

  // CSG node: R-functions / max / min / negation over leaves.
  bool csg(ValueId v, AnalyticModel& m) {
    v = follow(v);
    if (v < 0) return fail(p_.result, "uninitialised value");
    const Instr& in = p_.code[v];
    auto binaryNode = [&](CsgOp op) {
      if (!csg(in.a, m) || !csg(in.b, m)) return false;
      m.postfix.push_back({op, -1});
      return true;
    };
    switch (in.op) {
      case Op::ROr:
      case Op::Max: return binaryNode(CsgOp::Or);
      case Op::RAnd:
      case Op::Min: return binaryNode(CsgOp::And);
      case Op::RSub: return binaryNode(CsgOp::Sub);
      case Op::Neg:
        if (!csg(in.a, m)) return false;
        m.postfix.push_back({CsgOp::Neg, -1});
        return true;
      case Op::ZeroSetHint: {
        Poly3 q;
        if (!poly(in.b, q)) return false;
        return addLeaf(q, m);
      }
      case Op::Const:
      case Op::Input:
      case Op::Param:
      case Op::LoadVar:
      case Op::StoreVar:
      case Op::LoadIdx:
      case Op::StoreIdx:
      case Op::Add:
      case Op::Sub:
      case Op::Mul:
      case Op::Div:
      case Op::Pow:
      case Op::Square:
      case Op::Sqrt:
      case Op::Exp:
      case Op::Log:
      case Op::Log10:
      case Op::Sin:
      case Op::Cos:
      case Op::Tan:
      case Op::Asin:
      case Op::Acos:
      case Op::Atan:
      case Op::Atan2:
      case Op::Sinh:
      case Op::Cosh:
      case Op::Tanh:
      case Op::Abs:
      case Op::Floor:
      case Op::Ceil:
      case Op::Trunc:
      case Op::Frac:
      case Op::Round:
      case Op::Fmod:
      case Op::Lt:
      case Op::Le:
      case Op::Gt:
      case Op::Ge:
      case Op::EqEps:
      case Op::NeEps:
      case Op::And:
      case Op::Or:
      case Op::Not:
      case Op::Select:
      case Op::If:
      case Op::Else:
      case Op::EndIf:
      case Op::Loop:
      case Op::LoopTest:
      case Op::EndLoop: {  // a leaf (poly() says whether it is one)
        Poly3 q;
        if (!poly(v, q)) return false;
        return addLeaf(q, m);
      }
    }
    return false;
  }

  bool addLeaf(Poly3 q, AnalyticModel& m) {
    q.trim();
    m.leaves.push_back(q);
    m.postfix.push_back({CsgOp::Leaf, static_cast<int>(m.leaves.size() - 1)});
    return true;
  }

  bool poly(ValueId v, Poly3& out) {
    v = follow(v);
    if (v < 0) return fail(p_.result, "uninitialised value");
    auto memo = cache_.find(v);
    if (memo != cache_.end()) {
      out = memo->second;
      return true;
    }
    const Instr& in = p_.code[v];
    Poly3 a, b;
    bool ok = true;
    switch (in.op) {
      case Op::Const: out = Poly3::constant(in.imm); break;
      case Op::Param:
        out = Poly3::constant(in.ia < static_cast<int>(params_.size()) ? params_[in.ia] : 0.0);
        break;
      case Op::Input:
        if (in.ia > 2) return fail(v, "a coordinate beyond x[3]");
        out = Poly3::variable(in.ia);
        break;
      case Op::LoadVar: {  // an x slot never stored: its input
        const std::string& n = p_.slots[in.ia].name;
        int axis = n.size() > 2 ? n[2] - '1' : -1;
        if (axis < 0 || axis > 2) return fail(v, "a coordinate beyond x[3]");
        out = Poly3::variable(axis);
        break;
      }
      case Op::Neg:
        ok = poly(in.a, out);
        if (ok) polyScale(out, -1.0);
        break;
      case Op::Add:
      case Op::Sub:
        ok = poly(in.a, a) && poly(in.b, b);
        if (ok) polyAdd(a, b, in.op == Op::Add ? 1.0 : -1.0, out);
        break;
      case Op::Mul:
        ok = poly(in.a, a) && poly(in.b, b);
        if (ok && !polyMul(a, b, out)) return fail(v, "a product of degree above 4");
        break;
      case Op::Square:
        ok = poly(in.a, a);
        if (ok && !polyMul(a, a, out)) return fail(v, "a square of degree above 4");
        break;
      case Op::Div:
        ok = poly(in.a, a) && poly(in.b, b);
        if (ok) {
          if (b.degree != 0 || b.c[0] == 0.0) return fail(v, "a division by a non-constant");
          out = a;
          polyScale(out, 1.0 / b.c[0]);
        }
        break;
      case Op::Pow: {
        ok = poly(in.a, a) && poly(in.b, b);
        if (!ok) break;
        double e = b.c[0];
        if (b.degree != 0 || e < 0 || e != std::floor(e) || e > 4)
          return fail(v, "a power that is not a constant integer 0..4");
        out = Poly3::constant(1.0);
        for (int k = 0; k < static_cast<int>(e); ++k)
          if (!polyMul(out, a, out)) return fail(v, "a power of degree above 4");
        break;
      }
      case Op::StoreVar:
      case Op::LoadIdx:
      case Op::StoreIdx:
      case Op::Sqrt:
      case Op::Exp:
      case Op::Log:
      case Op::Log10:
      case Op::Sin:
      case Op::Cos:
      case Op::Tan:
      case Op::Asin:
      case Op::Acos:
      case Op::Atan:
      case Op::Atan2:
      case Op::Sinh:
      case Op::Cosh:
      case Op::Tanh:
      case Op::Abs:
      case Op::Min:
      case Op::Max:
      case Op::Floor:
      case Op::Ceil:
      case Op::Trunc:
      case Op::Frac:
      case Op::Round:
      case Op::Fmod:
      case Op::ROr:
      case Op::RAnd:
      case Op::RSub:
      case Op::Lt:
      case Op::Le:
      case Op::Gt:
      case Op::Ge:
      case Op::EqEps:
      case Op::NeEps:
      case Op::And:
      case Op::Or:
      case Op::Not:
      case Op::Select:
      case Op::ZeroSetHint:
      case Op::If:
      case Op::Else:
      case Op::EndIf:
      case Op::Loop:
      case Op::LoopTest:
      case Op::EndLoop:
        return fail(v, std::string("the non-polynomial operation '") + opInfo(in.op).name + "'");
    }
    if (!ok) return false;
    out.trim();
    cache_[v] = out;
    return true;
  }

  const Program& p_;
  std::span<const double> params_;
  std::vector<ValueId> loadSource_;
  std::unordered_map<ValueId, Poly3> cache_;
  std::string reason_;
  bool hintMode_ = true;
};

// The stationary point of a quadric leaf whose quadratic part is definite (a sphere's or an
// ellipsoid's centre); false for other leaves.
bool quadricCentre(const Poly3& p, double c[3]) {
  if (p.degree != 2) return false;
  // gradient 2 A x + b = 0, with A's diagonal the x_a^2 coefficients, off-diagonal half the
  // x_a x_b ones
  double A[3][3], b[3];
  for (int a = 0; a < 3; ++a) {
    int e[3] = {0, 0, 0};
    e[a] = 1;
    b[a] = p.c[monomialIndex(e[0], e[1], e[2])];
    for (int k = 0; k < 3; ++k) {
      int f[3] = {0, 0, 0};
      ++f[a];
      ++f[k];
      const double v = p.c[monomialIndex(f[0], f[1], f[2])];
      A[a][k] = a == k ? v : 0.5 * v;
    }
  }
  // definite: the leading minors alternate (negative definite) or are all positive
  const double m1 = A[0][0], m2 = A[0][0] * A[1][1] - A[0][1] * A[1][0];
  const double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
                     A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                     A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
  const bool positive = m1 > 0 && m2 > 0 && det > 0, negative = m1 < 0 && m2 > 0 && det < 0;
  if (!positive && !negative) return false;
  // Cramer's rule on 2 A x = -b
  for (int a = 0; a < 3; ++a) {
    double M[3][3];
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) M[r][k] = k == a ? -0.5 * b[r] : A[r][k];
    const double d = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
                     M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                     M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
    c[a] = d / det;
  }
  return std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2]);
}

// The model's expansion point: the mean of its quadric leaves' centres (the origin without
// one), rounded to float so that the float ray routines subtract the same point.
void modelCentre(const std::vector<Poly3>& leaves, double centre[3]) {
  double sum[3] = {0, 0, 0};
  int n = 0;
  for (const Poly3& p : leaves) {
    double c[3];
    if (!quadricCentre(p, c)) continue;
    for (int a = 0; a < 3; ++a) sum[a] += c[a];
    ++n;
  }
  for (int a = 0; a < 3; ++a) centre[a] = n ? static_cast<float>(sum[a] / n) : 0.0;
}

// The leaf scaled by a power of two that brings its largest coefficient into [0.5, 1): the
// same sign everywhere and the same zero set, so the same CSG sign (max, min and negation
// commute with a positive scale), and coefficients float holds whatever the model's scale (a
// model whose values pass 1e38 would otherwise overflow float).
Poly3 normalised(Poly3 p) {
  double big = 0;
  for (double c : p.c) big = std::max(big, std::fabs(c));
  if (!(big > 0) || !std::isfinite(big)) return p;
  int e = 0;
  std::frexp(big, &e);
  for (double& c : p.c) c = std::ldexp(c, -e);
  return p;
}

template <typename T>
T combine(const AnalyticModel& m, const T* leafValues) {
  T stack[64];
  int sp = 0;
  for (const CsgNode& n : m.postfix) {
    switch (n.op) {
      case CsgOp::Leaf: stack[sp++] = leafValues[n.leaf]; break;
      case CsgOp::Neg: stack[sp - 1] = -stack[sp - 1]; break;
      case CsgOp::Or:
        --sp;
        stack[sp - 1] = std::max(stack[sp - 1], stack[sp]);
        break;
      case CsgOp::And:
        --sp;
        stack[sp - 1] = std::min(stack[sp - 1], stack[sp]);
        break;
      case CsgOp::Sub:
        --sp;
        stack[sp - 1] = std::min(stack[sp - 1], -stack[sp]);
        break;
    }
  }
  return stack[0];
}

}  // namespace

AnalyticRecognition recogniseAnalytic(const Program& p, std::span<const double> params) {
  AnalyticRecognition r = Recogniser(p, params).run();
  if (r.model) {
    // the combine() stack is fixed-size: bound the tree depth
    int sp = 0, maxSp = 0;
    for (const CsgNode& n : r.model->postfix) {
      sp += n.op == CsgOp::Leaf ? 1 : (n.op == CsgOp::Neg ? 0 : -1);
      maxSp = std::max(maxSp, sp);
    }
    if (maxSp > 64) {
      r.model.reset();
      r.reason = "the CSG tree is deeper than 64";
    } else {
      modelCentre(r.model->leaves, r.model->centre);
      for (const Poly3& leaf : r.model->leaves)
        r.model->centred.push_back(normalised(polyTranslate(leaf, r.model->centre)));
      for (const Poly3& leaf : r.model->centred) {
        std::vector<SparseTerm> terms;
        for (int m = 0; m < kMonomials; ++m)
          if (leaf.c[m] != 0.0) {
            auto e = monomialExponents(m);
            terms.push_back({leaf.c[m],
                             {static_cast<unsigned char>(e[0]), static_cast<unsigned char>(e[1]),
                              static_cast<unsigned char>(e[2])}});
          }
        r.model->sparse.push_back(std::move(terms));
      }
    }
  }
  return r;
}

const Poly3& rayLeaf(const AnalyticModel& m, size_t i) {
  return m.centred.size() == m.leaves.size() ? m.centred[i] : m.leaves[i];
}

void rayCentre(const AnalyticModel& m, double c[3]) {
  const bool centred = m.centred.size() == m.leaves.size();
  for (int a = 0; a < 3; ++a) c[a] = centred ? m.centre[a] : 0.0;
}

double csgCombine(const AnalyticModel& m, const double* leafValues) {
  return combine(m, leafValues);
}

// P(o + s d) for a leaf given by its non-zero terms, with the powers of (o + s d) per axis
// precomputed once per ray (pw[axis][e][k] = coefficient of s^k in (o + s d)^e).
template <typename T>
void restrictSparse(const std::vector<SparseTerm>& terms, const T pw[3][5][5], T q[5]) {
  for (int k = 0; k < 5; ++k) q[k] = 0;
  for (const SparseTerm& term : terms) {
    const int ex = term.e[0], ey = term.e[1], ez = term.e[2];
    T xy[5] = {0, 0, 0, 0, 0};
    for (int a = 0; a <= ex; ++a)
      for (int b = 0; b <= ey; ++b) xy[a + b] += pw[0][ex][a] * pw[1][ey][b];
    const T c = T(term.c);
    for (int ab = 0; ab <= ex + ey; ++ab)
      for (int cz = 0; cz <= ez; ++cz) q[ab + cz] += c * xy[ab] * pw[2][ez][cz];
  }
}

template <typename T>
AnalyticHit analyticIntersect(const AnalyticModel& m, const T o[3], const T d[3], T t0, T t1,
                              bool seekExit) {
  // Work about the model's centre C, in s = t - tm from the ray's point nearest C (clamped to
  // the range): small coefficients and a small offset, so float keeps a far or tiny model's
  // digits (the GLSL twin, gpu/shaders/root_analytic.glsl, and the packet routine do the same).
  AnalyticHit h;
  double cd[3];
  rayCentre(m, cd);
  const T oc[3] = {o[0] - T(cd[0]), o[1] - T(cd[1]), o[2] - T(cd[2])};
  const T tm = std::min(std::max(-(oc[0] * d[0] + oc[1] * d[1] + oc[2] * d[2]), t0), t1);
  const T o0[3] = {oc[0] + tm * d[0], oc[1] + tm * d[1], oc[2] + tm * d[2]};
  const T lo = t0 - tm, hi = t1 - tm;
  const size_t L = m.leaves.size();
  T stackQ[5 * kAnalyticStackLeaves], stackRoots[4 * kAnalyticStackLeaves],
      stackV[kAnalyticStackLeaves];
  std::vector<T> heapQ, heapRoots, heapV;
  T *q = stackQ, *roots = stackRoots, *values = stackV;
  if (L > static_cast<size_t>(kAnalyticStackLeaves)) {
    heapQ.resize(5 * L);
    heapRoots.resize(4 * L);
    heapV.resize(L);
    q = heapQ.data(), roots = heapRoots.data(), values = heapV.data();
  }
  T pw[3][5][5] = {};
  for (int ax = 0; ax < 3; ++ax) {
    pw[ax][0][0] = 1;
    for (int e = 1; e <= m.maxDegree; ++e)
      for (int k = 0; k <= e; ++k)
        pw[ax][e][k] = o0[ax] * pw[ax][e - 1][k] + (k > 0 ? d[ax] * pw[ax][e - 1][k - 1] : T(0));
  }
  const bool haveSparse = m.sparse.size() == L;
  int nRoots = 0;
  for (size_t i = 0; i < L; ++i) {
    if (haveSparse)
      restrictSparse(m.sparse[i], pw, &q[5 * i]);
    else
      restrictToRay(rayLeaf(m, i), o0, d, &q[5 * i]);
    T r[4];
    int n = solve::solvePolynomial(&q[5 * i], m.leaves[i].degree, r);
    for (int k = 0; k < n; ++k)
      if (r[k] > lo && r[k] < hi) roots[nRoots++] = r[k];
  }
  std::sort(roots, roots + nRoots);
  h.roots = nRoots;
  auto inside = [&](T s) {
    for (size_t i = 0; i < L; ++i)
      values[i] = solve::hornerSigned(&q[5 * i], m.leaves[i].degree, s);
    return combine(m, values) > T(0);
  };
  T segStart = lo;
  for (int k = 0; k <= nRoots; ++k) {
    T segEnd = k < nRoots ? roots[k] : hi;
    if (k < nRoots && segEnd <= segStart) continue;
    if (inside(T(0.5) * (segStart + segEnd)) != seekExit) {
      h.hit = true;
      h.t = segStart == lo ? t0 : tm + segStart;
      return h;
    }
    segStart = segEnd;
  }
  return h;
}

template AnalyticHit analyticIntersect<double>(const AnalyticModel&, const double*, const double*,
                                               double, double, bool);
template AnalyticHit analyticIntersect<float>(const AnalyticModel&, const float*, const float*,
                                              float, float, bool);

}  // namespace hfc
