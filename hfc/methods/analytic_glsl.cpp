// Emits the per-model GLSL of the analytic method from the recognised CSG tree.
#include "hfc/methods/analytic_glsl.h"

#include <sstream>

namespace hfc {

std::string emitAnalyticGlsl(const AnalyticModel& m) {
  std::ostringstream os;
  const size_t n = m.leaves.size();
  os << "#define HF_LEAVES " << n << "\n";
  os << "const int hf_leaf_degree[" << n << "] = int[" << n << "](";
  for (size_t i = 0; i < n; ++i) os << (i ? ", " : "") << m.leaves[i].degree;
  os << ");\n";
  os << "uniform float hf_poly[" << 35 * n << "];\n";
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
      default: {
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
  return os.str();
}

std::vector<float> analyticUniforms(const AnalyticModel& m) {
  std::vector<float> u;
  u.reserve(35 * m.leaves.size());
  for (const Poly3& p : m.leaves)
    for (double c : p.c) u.push_back(static_cast<float>(c));
  return u;
}

}  // namespace hfc
