// Hand-built IR programs for the evaluator tests: the lowering's shape (x copied into
// X slots by StoreVar from Input, then loads), binary/unary op programs, a loop, an if.
#pragma once

#include "hfc/ir/ir.h"

namespace hfc::test {

// x[1..3] copied to X slots 0..2, like the lowering does.
struct ModelBuilder {
  Program p;
  Builder b{p};
  int xs = 0;
  ModelBuilder() {
    p.xDim = 3;
    xs = b.newArray("x", 3, SlotRole::X);
    for (int i = 0; i < 3; ++i) b.store(xs + i, b.input(i));
  }
  ValueId x(int i) { return b.load(xs + i); }  // 0-based
  Program finish(ValueId result) {
    p.result = result;
    return p;
  }
};

// f = op(x1, x2) (or op(x1) for unary ops, op(x1, x2, x3) for Select).
inline Program opProgram(Op op) {
  ModelBuilder m;
  int ar = opInfo(op).arity;
  ValueId a = m.x(0), b = m.x(1), c = m.x(2);
  ValueId r;
  if (ar == 1)
    r = m.b.unary(op, a);
  else if (ar == 2)
    r = m.b.binary(op, a, b);
  else
    r = m.b.select(a, b, c);
  return m.finish(r);
}

// f = x1 ^ x2 with constant operands: cst ^ cst.
inline Program constBinary(Op op, double a, double b) {
  Program p;
  Builder bd(p);
  p.result = bd.binary(op, bd.constant(a), bd.constant(b));
  return p;
}

}  // namespace hfc::test
