// A generator of random IR programs for the pass and evaluator tests: expressions over
// inputs, parameters and slots, nested ifs, bounded while loops, arrays, occasional trapping
// ops and uninitialised reads.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "ir_fixtures.h"

namespace hfc::test {

struct Gen {
  std::mt19937 rng;
  ModelBuilder m;
  std::vector<int> scalars;
  int arr = 0;
  explicit Gen(unsigned seed) : rng(seed) {
    for (char k = '0'; k < '4'; ++k) scalars.push_back(m.b.newSlot(std::string(1, 'v') + k));
    arr = m.b.newArray("arr", 3);
    m.p.aDim = 2;
  }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); }
  ValueId leaf() {
    switch (pick(6)) {
      case 0: return m.b.constant(pick(7) - 3 + 0.5 * pick(2));
      case 1: return m.b.param(pick(2));
      case 2:
        return m.b.load(scalars[pick(12) == 0 ? 2 + pick(2) : pick(2)]);  // rarely uninitialised
      case 3:
        if (pick(4) == 0) return m.b.loadIndexed(arr, 3, m.b.constant(1 + pick(3)));
        return m.b.load(scalars[pick(2)]);
      default: return m.x(pick(3));
    }
  }
  ValueId expr(int depth) {
    if (depth <= 0 || pick(4) == 0) return leaf();
    // The first entries never trap; the last ones (sqrt, log / div, pow) are drawn rarely.
    static const Op un[] = {Op::Neg,   Op::Sin,  Op::Abs,  Op::Square,
                            Op::Round, Op::Tanh, Op::Sqrt, Op::Log};
    static const Op bin[] = {Op::Add, Op::Sub,  Op::Mul,   Op::Min, Op::Max,
                             Op::ROr, Op::RAnd, Op::RSub,  Op::Lt,  Op::EqEps,
                             Op::And, Op::Fmod, Op::Atan2, Op::Div, Op::Pow};
    int k = pick(10);
    bool trap = pick(8) == 0;
    if (k < 3) return m.b.unary(un[trap ? 6 + pick(2) : pick(6)], expr(depth - 1));
    if (k < 9)
      return m.b.binary(bin[trap ? 13 + pick(2) : pick(13)], expr(depth - 1), expr(depth - 1));
    return m.b.select(expr(depth - 1), expr(depth - 1), expr(depth - 1));
  }
  void stmts(int depth, int count) {
    for (int s = 0; s < count; ++s) {
      int k = pick(10);
      if (k < 5 || depth <= 0) {
        m.b.store(scalars[pick(4)], expr(3));
      } else if (k < 6) {
        ValueId idx = pick(2) ? m.b.constant(1 + pick(3))
                              : m.b.add(m.b.unary(Op::Abs, m.x(0)), m.b.constant(1));
        m.b.storeIndexed(arr, 3, idx, expr(2));
      } else if (k < 9) {
        m.b.beginIf(m.b.binary(Op::Gt, expr(2), expr(1)));
        stmts(depth - 1, 1 + pick(3));
        if (pick(2)) {
          m.b.beginElse();
          stmts(depth - 1, 1 + pick(3));
        }
        m.b.endIf();
      } else {
        int c = m.b.newSlot("c");
        m.b.store(c, m.b.constant(0));
        m.b.beginLoop(20);
        m.b.loopTest(m.b.binary(Op::Lt, m.b.load(c), m.b.add(m.b.constant(pick(4)), m.x(0))));
        stmts(depth - 1, 1 + pick(2));
        m.b.store(c, m.b.add(m.b.load(c), m.b.constant(1)));
        m.b.endLoop();
      }
    }
  }
  Program build() {
    m.b.store(scalars[0], m.x(0));
    m.b.store(scalars[1], m.b.constant(1));
    for (int k = 0; k < 3; ++k) m.b.storeIndexed(arr, 3, m.b.constant(k + 1), m.x(k));
    stmts(2, 3 + pick(4));
    return m.finish(m.b.add(expr(3), m.b.load(scalars[pick(2)])));
  }
};

}  // namespace hfc::test
