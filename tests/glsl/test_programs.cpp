// Hand-built IR programs for the GLSL tests (see test_programs.h).
#include "tests/glsl/test_programs.h"

namespace glsltest {

using hfc::Builder;
using hfc::Op;
using hfc::SlotRole;
using hfc::ValueId;

namespace {

struct Model {
  TestProgram t;
  Builder b{t.program};
  int x0 = 0;  // first x slot
  int s0 = 0;  // first s slot

  Model(const std::string& name, int aDim, int sDim) {
    t.name = name;
    hfc::Program& p = t.program;
    p.file = name + ".hf";
    p.objectName = name;
    p.aDim = aDim;
    p.sDim = sDim;
    b.setLoc({1, 1});
    x0 = b.newArray("x", 3, SlotRole::X);
    s0 = b.newArray("s", sDim, SlotRole::S);
    for (int i = 0; i < 3; ++i) b.store(x0 + i, b.input(i));
    for (int i = 0; i < sDim; ++i) p.attrSlots.push_back(s0 + i);
  }
  void line(int l) { b.setLoc({l, 3}); }
  ValueId x(int i) { return b.load(x0 + i); }
  ValueId c(double v) { return b.constant(v); }
  TestProgram done(ValueId result) {
    t.program.result = result;
    return std::move(t);
  }
};

}  // namespace

TestProgram sphereProgram() {
  Model m("sphere", 1, 3);
  m.t.params = {1.5};
  auto& b = m.b;
  m.line(3);
  ValueId r2 = b.binary(Op::Pow, b.param(0), m.c(2));
  m.line(4);
  ValueId d = b.add(b.add(b.sq(m.x(0)), b.sq(m.x(1))), b.sq(m.x(2)));
  m.line(5);
  for (int i = 0; i < 3; ++i) b.store(m.s0 + i, b.mul(m.c(0.5), b.add(m.x(i), m.c(1))));
  m.line(6);
  return m.done(b.sub(r2, d));
}

TestProgram csgProgram() {
  Model m("csg", 0, 1);
  auto& b = m.b;
  m.line(2);
  ValueId ball = b.sub(m.c(1.0), b.add(b.add(b.sq(m.x(0)), b.sq(m.x(1))), b.sq(m.x(2))));
  m.line(3);
  ValueId slab = b.sub(m.c(0.25), b.sq(b.binary(Op::Mul, m.x(2), m.c(1.3))));
  m.line(4);
  ValueId wave = b.binary(Op::Sub, b.unary(Op::Sin, b.mul(m.x(0), m.c(3.0))),
                          b.unary(Op::Exp, b.mul(m.x(1), m.c(0.5))));
  m.line(5);
  ValueId ang = b.binary(Op::Atan2, m.x(1), b.add(m.x(0), m.c(2.0)));
  m.line(6);
  ValueId u = b.binary(Op::ROr, ball, slab);
  ValueId v = b.binary(Op::RAnd, u, b.add(wave, m.c(1.7)));
  ValueId w = b.binary(Op::RSub, v, b.sub(ang, m.c(0.9)));
  m.line(7);
  b.store(m.s0, b.binary(Op::Max, ang, m.c(0.0)));
  return m.done(w);
}

TestProgram controlProgram() {
  Model m("control", 0, 2);
  auto& b = m.b;
  m.line(2);
  int arr = b.newArray("t", 4);
  for (int i = 0; i < 4; ++i) b.store(arr + i, b.mul(m.c(i + 1.0), m.x(0)));
  m.line(3);
  int i = b.newSlot("i");
  int acc = b.newSlot("acc");
  b.store(i, m.c(1));
  b.store(acc, m.c(0));
  m.line(4);  // while (i <= 2 + x[2]) { acc = acc + t[i]; i = i + 1; }
  b.beginLoop(hfc::kDefaultLoopCap);
  ValueId cond = b.binary(Op::Le, b.load(i), b.add(m.c(2.0), m.x(1)));
  b.loopTest(cond);
  m.line(5);
  b.store(acc, b.add(b.load(acc), b.loadIndexed(arr, 4, b.load(i))));
  m.line(6);
  b.store(i, b.add(b.load(i), m.c(1)));
  m.line(7);
  b.endLoop();
  m.line(8);  // if x[3] > 0 then t[round(x[1]*2+2.4)] = x[3]; s[1] = 1 else s[2] = acc endif
  b.beginIf(b.binary(Op::Gt, m.x(2), m.c(0)));
  m.line(9);
  b.storeIndexed(arr, 4, b.add(b.mul(m.x(0), m.c(2)), m.c(2.4)), m.x(2));
  b.store(m.s0, m.c(1));
  m.line(10);
  b.beginElse();
  m.line(11);
  b.store(m.s0 + 1, b.load(acc));
  m.line(12);
  b.endIf();
  m.line(13);
  ValueId sel = b.select(b.binary(Op::Lt, m.x(0), m.c(0)), b.loadIndexed(arr, 4, m.c(2)),
                         b.loadIndexed(arr, 4, m.c(3)));
  ValueId sum = b.add(b.load(acc), sel);
  return m.done(b.sub(sum, b.sq(m.x(2))));
}

TestProgram allOpsProgram() {
  Model m("allops", 2, 1);
  m.t.params = {0.25, -0.5};
  auto& b = m.b;
  m.line(2);
  // u in [0.2, 0.6] for |x| <= 1: inside every domain below
  ValueId u = b.add(m.c(0.4), b.mul(m.c(0.2), m.x(0)));
  ValueId v = b.add(m.c(1.5), b.mul(m.c(0.3), m.x(1)));
  ValueId w = b.add(m.x(2), b.param(0));
  ValueId acc = b.neg(u);
  int line = 3;
  auto addTerm = [&](ValueId t) {
    m.line(line++);
    acc = b.add(acc, t);
  };
  for (Op op : {Op::Sqrt,  Op::Exp,  Op::Log,   Op::Log10,  Op::Sin,  Op::Cos, Op::Tan,   Op::Asin,
                Op::Acos,  Op::Atan, Op::Sinh,  Op::Cosh,   Op::Tanh, Op::Abs, Op::Floor, Op::Ceil,
                Op::Trunc, Op::Frac, Op::Round, Op::Square, Op::Neg,  Op::Not})
    addTerm(b.unary(op, op == Op::Floor || op == Op::Ceil || op == Op::Trunc || op == Op::Round ||
                                op == Op::Frac
                            ? b.mul(v, m.c(2.7))
                            : u));
  for (Op op : {Op::Add, Op::Sub,  Op::Mul,   Op::Div,   Op::Pow,  Op::Atan2, Op::Min,
                Op::Max, Op::Fmod, Op::ROr,   Op::RAnd,  Op::RSub, Op::Lt,    Op::Le,
                Op::Gt,  Op::Ge,   Op::EqEps, Op::NeEps, Op::And,  Op::Or})
    addTerm(b.binary(op, v, u));
  addTerm(b.binary(Op::Pow, w, m.c(3)));
  addTerm(b.binary(Op::Pow, v, m.c(-2)));
  addTerm(b.binary(Op::Pow, w, m.c(5)));
  addTerm(b.mul(m.c(1e-4), b.binary(Op::Pow, v, m.c(20))));
  addTerm(b.binary(Op::Mul, b.param(1), w));
  addTerm(b.select(b.binary(Op::Gt, w, m.c(0)), u, v));
  addTerm(b.zeroSetHint(b.mul(u, v), b.sq(u)));
  m.line(line);
  b.store(m.s0, b.unary(Op::Cos, w));
  return m.done(acc);
}

TestProgram endlessProgram() {
  Model m("endless", 0, 1);
  auto& b = m.b;
  m.line(2);
  int k = b.newSlot("k");
  b.store(k, m.c(0));
  m.line(3);
  b.beginLoop(hfc::kDefaultLoopCap);
  b.loopTest(m.c(1));
  b.store(k, b.add(b.load(k), m.c(1)));
  b.endLoop();
  m.line(4);
  return m.done(b.sub(b.load(k), m.x(0)));
}

std::vector<TestProgram> allPrograms() {
  std::vector<TestProgram> v;
  v.push_back(sphereProgram());
  v.push_back(csgProgram());
  v.push_back(controlProgram());
  v.push_back(allOpsProgram());
  return v;
}

}  // namespace glsltest
