// Emits the per-model GLSL of the analytic method from the recognised CSG tree. Everything
// that depends on the tree's shape is unrolled here with constant indices (Mesa's llvmpipe
// spills dynamically indexed arrays to memory, which made a generic loop over monomials
// ten times slower): the restriction of each leaf to the ray, each leaf's solver call for
// its degree, the leaf values at a point of the ray, and the CSG combination.
#include "hfc/methods/analytic_glsl.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "hfc/methods/solvers.h"

namespace hfc {

namespace {

int binomial(int n, int k) {
  int r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

const char* kAxis = "xyz";

// Name of binom(e, k) o^(e-k) d^k along an axis, declared by emitPowers.
std::string powerTerm(int axis, int e, int k) {
  std::ostringstream n;
  n << 'p' << kAxis[axis] << e << k;
  return n.str();
}

// o.x^e as ox<e>, d.x^e as dx<e>, and every binom(e, k) o^(e-k) d^k term, per axis.
void emitPowers(std::ostringstream& os, int maxDeg) {
  for (int ax = 0; ax < 3; ++ax) {
    const char a = kAxis[ax];
    for (int e = 1; e <= maxDeg; ++e) {
      os << "  float o" << a << e << " = o." << a;
      if (e > 1) os << " * o" << a << e - 1;
      os << ";\n  float d" << a << e << " = d." << a;
      if (e > 1) os << " * d" << a << e - 1;
      os << ";\n";
    }
    for (int e = 1; e <= maxDeg; ++e)
      for (int k = 0; k <= e; ++k) {
        os << "  float " << powerTerm(ax, e, k) << " = " << binomial(e, k) << ".0";
        if (e - k > 0) os << " * o" << a << (e - k);
        if (k > 0) os << " * d" << a << k;
        os << ";\n";
      }
  }
}

void emitRestrict(std::ostringstream& os, const AnalyticModel& m) {
  os << "// Leaf i restricted to the ray o + s d: q[5 i + k] = coefficient of s^k.\n";
  os << "void hf_restrict(vec3 o, vec3 d, out float q[HF_LEAVES * 5]) {\n";
  emitPowers(os, m.maxDegree);
  for (size_t i = 0; i < m.leaves.size(); ++i) {
    const Poly3& p = rayLeaf(m, i);
    std::ostringstream terms[5];
    for (int mono = 0; mono < kMonomials; ++mono) {
      if (p.c[mono] == 0.0) continue;
      auto e = monomialExponents(mono);
      std::string u = "hf_poly[" + std::to_string(35 * i + mono) + "]";
      for (int ka = 0; ka <= e[0]; ++ka)
        for (int kb = 0; kb <= e[1]; ++kb)
          for (int kc = 0; kc <= e[2]; ++kc) {
            std::string t = u;
            const int ks[3] = {ka, kb, kc};
            for (int ax = 0; ax < 3; ++ax)
              if (e[ax] > 0) t += " * " + powerTerm(ax, e[ax], ks[ax]);
            std::ostringstream& dst = terms[ka + kb + kc];
            dst << (dst.tellp() > 0 ? " + " : "") << t;
          }
    }
    for (int k = 0; k < 5; ++k) {
      std::string s = terms[k].str();
      os << "  q[" << 5 * i + k << "] = " << (s.empty() ? "0.0" : s) << ";\n";
    }
  }
  os << "}\n";
}

// Root slots of a leaf in hf_leaf_roots' array: its degree (none for a constant).
int rootSlots(const Poly3& p) { return std::max(p.degree, 0); }

void emitLeafRoots(std::ostringstream& os, const AnalyticModel& m) {
  os << "// Every leaf's roots in (lo, hi) in its slots of roots[] (HF_NO_ROOT where there is\n"
        "// none); returns how many there are.\n";
  os << "int hf_leaf_roots(float q[HF_LEAVES * 5], float lo, float hi,\n"
        "                  out float roots[HF_MAX_ROOTS]) {\n";
  os << "  int n = 0;\n  float r[4];\n  float qi[5];\n  int c;\n";
  int slots = 0;
  for (const Poly3& p : m.leaves) slots += rootSlots(p);
  if (slots == 0) os << "  roots[0] = HF_NO_ROOT;\n";  // HF_MAX_ROOTS is at least 1
  int slot = 0;
  for (size_t i = 0; i < m.leaves.size(); ++i) {
    const int deg = m.leaves[i].degree;
    const size_t b = 5 * i;
    if (deg <= 0) continue;
    if (deg <= 2) {  // a plane's second root goes to the scratch r[0]
      os << "  leafRoots2(q[" << b << "], q[" << b + 1 << "], "
         << (deg == 2 ? "q[" + std::to_string(b + 2) + "]" : "0.0") << ", " << deg
         << ", lo, hi, roots[" << slot << "], "
         << (deg == 2 ? "roots[" + std::to_string(slot + 1) + "]" : "r[0]") << ", n);\n";
      slot += deg;
      continue;
    }
    os << "  qi = float[5](q[" << b << "], q[" << b + 1 << "], q[" << b + 2 << "], q[" << b + 3
       << "], q[" << b + 4 << "]);\n";
    os << "  c = solvePoly(qi, " << deg << ", r);\n";
    for (int k = 0; k < deg; ++k) {
      os << "  roots[" << slot + k << "] = " << k << " < c && r[" << k << "] > lo && r[" << k
         << "] < hi ? r[" << k << "] : HF_NO_ROOT;\n";
      os << "  if (roots[" << slot + k << "] != HF_NO_ROOT) ++n;\n";
    }
    slot += deg;
  }
  os << "  return n;\n}\n";
}

// solve::signNoise<float>(deg) as a GLSL literal (exact: a small multiple of a power of 2).
std::string noiseLiteral(int deg) {
  std::ostringstream os;
  os << std::scientific << std::setprecision(9) << solve::signNoise<float>(deg);
  return os.str();
}

void emitCsgAt(std::ostringstream& os, const AnalyticModel& m) {
  os << "// The CSG function (max/min form) at ray parameter s.\n";
  os << "float hf_csg_at(float q[HF_LEAVES * 5], float s) {\n  float v[HF_LEAVES];\n";
  for (size_t i = 0; i < m.leaves.size(); ++i) {
    int deg = m.leaves[i].degree;
    // Horner with constant indices, and its rounding bound: 0 within it, as
    // solve::hornerSigned on the CPU
    std::string h = "q[" + std::to_string(5 * i + deg) + "]";
    std::string b = "abs(q[" + std::to_string(5 * i + deg) + "])";
    for (int k = deg - 1; k >= 0; --k) {
      h = "(" + h + ") * s + q[" + std::to_string(5 * i + k) + "]";
      b = "(" + b + ") * abs(s) + abs(q[" + std::to_string(5 * i + k) + "])";
    }
    os << "  v[" << i << "] = " << h << ";\n";
    os << "  if (abs(v[" << i << "]) <= " << noiseLiteral(deg) << " * (" << b << ")) v[" << i
       << "] = 0.0;\n";
  }
  os << "  return hf_csg(v);\n}\n";
}

}  // namespace

std::string emitAnalyticGlsl(const AnalyticModel& m) {
  std::ostringstream os;
  const size_t n = m.leaves.size();
  int maxRoots = 0;
  for (const Poly3& p : m.leaves) maxRoots += rootSlots(p);
  maxRoots = std::max(maxRoots, 1);
  os << "#define HF_LEAVES " << n << "\n";
  os << "#define HF_MAX_ROOTS " << maxRoots << "\n";
  // 35 coefficients per leaf (expanded about the centre), then the centre
  os << "uniform float hf_poly[" << 35 * n + 3 << "];\n";
  os << "#define HF_CENTRE vec3(hf_poly[" << 35 * n << "], hf_poly[" << 35 * n + 1 << "], hf_poly["
     << 35 * n + 2 << "])\n";
  os << "#define HF_NO_ROOT 3.0e38  // a root slot without a root (above any span)\n";
  os << "// gpu/shaders/root_analytic.glsl\n";
  os << "int solvePoly(float q[5], int deg, out float roots[4]);\n";
  os << "void leafRoots2(float a0, float a1, float a2, int deg, float lo, float hi, out float r0,\n"
        "                out float r1, inout int count);\n";
  os << "float hf_csg(float v[HF_LEAVES]) {\n";
  // postfix -> straight-line code on numbered temporaries
  std::vector<int> stack;
  int next = 0;
  for (const CsgNode& node : m.postfix) {
    int id = next++;
    os << "  float c" << id << " = ";
    switch (node.op) {
      case CsgOp::Leaf: os << "v[" << node.leaf << "]"; break;
      case CsgOp::Neg: {
        int a = stack.back();
        stack.pop_back();
        os << "-c" << a;
        break;
      }
      case CsgOp::Or:
      case CsgOp::And:
      case CsgOp::Sub: {
        int b = stack.back();
        stack.pop_back();
        int a = stack.back();
        stack.pop_back();
        if (node.op == CsgOp::Or) os << "max(c" << a << ", c" << b << ")";
        if (node.op == CsgOp::And) os << "min(c" << a << ", c" << b << ")";
        if (node.op == CsgOp::Sub) os << "min(c" << a << ", -c" << b << ")";
        break;
      }
    }
    os << ";\n";
    stack.push_back(id);
  }
  os << "  return c" << stack.back() << ";\n}\n";
  emitRestrict(os, m);
  emitLeafRoots(os, m);
  emitCsgAt(os, m);
  return os.str();
}

std::vector<float> analyticUniforms(const AnalyticModel& m) {
  std::vector<float> u;
  u.reserve(35 * m.leaves.size() + 3);
  for (size_t i = 0; i < m.leaves.size(); ++i)
    for (double c : rayLeaf(m, i).c) u.push_back(static_cast<float>(c));
  double centre[3];
  rayCentre(m, centre);
  for (double c : centre) u.push_back(static_cast<float>(c));
  return u;
}

}  // namespace hfc
