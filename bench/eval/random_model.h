// A generated, well-formed FRep model for the batch benchmark: a random CSG tree of spheres,
// ellipsoids and blocks joined by R-functions, min and max, built depth-first (the order a
// HyperFun text of the tree would lower to), with at least minOps operations.
#pragma once

#include <random>

#include "hfc/ir/ir.h"

namespace frep::bench {

inline int countOps(const hfc::Program& p) {
  int n = 0;
  for (const hfc::Instr& in : p.code)
    if (in.op != hfc::Op::Const && in.op != hfc::Op::Input && in.op != hfc::Op::Param) ++n;
  return n;
}

class RandomModel {
 public:
  explicit RandomModel(unsigned seed) : rng_(seed) {}

  hfc::Program build(int minOps) {
    hfc::Program p;
    p.objectName = "random_csg";
    hfc::Builder b(p);
    x_ = b.input(0);
    y_ = b.input(1);
    z_ = b.input(2);
    // About 10.5 operations per primitive including its share of the joins.
    int prims = minOps / 10 + 1;
    while (true) {
      p.code.resize(3);
      p.result = tree(b, prims);
      if (countOps(p) >= minOps) break;
      prims += prims / 20 + 1;
    }
    return p;
  }

 private:
  double u(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  hfc::ValueId tree(hfc::Builder& b, int n) {
    if (n == 1) return primitive(b);
    int left = 1 + pick(n - 1);
    hfc::ValueId l = tree(b, left);
    hfc::ValueId r = tree(b, n - left);
    static const hfc::Op joins[] = {hfc::Op::ROr,  hfc::Op::ROr, hfc::Op::RAnd,
                                    hfc::Op::RSub, hfc::Op::Min, hfc::Op::Max};
    return b.binary(joins[pick(6)], l, r);
  }

  hfc::ValueId primitive(hfc::Builder& b) {
    auto C = [&](double v) { return b.constant(v); };
    hfc::ValueId dx = b.sub(x_, C(u(-1, 1))), dy = b.sub(y_, C(u(-1, 1))),
                 dz = b.sub(z_, C(u(-1, 1)));
    switch (pick(3)) {
      case 0: {  // sphere: r - |d|
        hfc::ValueId d2 = b.add(b.add(b.mul(dx, dx), b.mul(dy, dy)), b.sq(dz));
        return b.sub(C(u(0.05, 0.3)), b.unary(hfc::Op::Sqrt, d2));
      }
      case 1: {  // ellipsoid: 1 - (dx/a)^2 - (dy/b)^2 - (dz/c)^2
        hfc::ValueId ex = b.sq(b.mul(dx, C(1 / u(0.05, 0.3))));
        hfc::ValueId ey = b.sq(b.mul(dy, C(1 / u(0.05, 0.3))));
        hfc::ValueId ez = b.mul(b.mul(dz, dz), C(1 / u(0.01, 0.1)));
        return b.sub(b.sub(b.sub(C(1), ex), ey), ez);
      }
      default: {  // block: min over axes of (half - |d|)
        hfc::ValueId ax = b.sub(C(u(0.05, 0.3)), b.unary(hfc::Op::Abs, dx));
        hfc::ValueId ay = b.sub(C(u(0.05, 0.3)), b.unary(hfc::Op::Abs, dy));
        hfc::ValueId az = b.sub(C(u(0.05, 0.3)), b.unary(hfc::Op::Abs, dz));
        return b.binary(hfc::Op::Min, b.binary(hfc::Op::Min, ax, ay), az);
      }
    }
  }

  std::mt19937 rng_;
  hfc::ValueId x_ = 0, y_ = 1, z_ = 2;
};

}  // namespace frep::bench
