// Lowering + semantics: compile HyperFun text, evaluate the IR with the strict point
// evaluator, and check the original's quirks (precedence, R-functions, s handling, calls,
// in-place space maps, run-time errors) and the compiler's messages.
#include <gtest/gtest.h>

#include <cmath>

#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"

using namespace hfc;

namespace {

std::string wrap(const std::string& body) { return "my_model(x[3], a[1]) { " + body + " }"; }

CompiledModel build(const std::string& text, bool optimize = true, const std::string& object = "") {
  CompileOptions o;
  o.optimize = optimize;
  o.objectName = object;
  return compileSource(text, "t.hf", o);
}

std::string errors(const CompiledModel& m) {
  std::string s;
  for (const Diagnostic& d : m.diagnostics) s += formatDiagnostic(d);
  return s;
}

PointResult evalAt(const std::string& text, std::vector<double> x, std::vector<double> a = {0.0},
                   bool optimize = true) {
  CompiledModel m = build(text, optimize);
  EXPECT_TRUE(m.ok) << errors(m);
  if (!m.ok) return {};
  PointEvaluator ev(m.program);
  x.resize(std::max<size_t>(x.size(), m.program.xDim), 0.0);
  a.resize(std::max(1, m.program.aDim), 0.0);
  return ev.eval(x, a);
}

// Value of `expr` at x, both without and with the passes (they must agree).
double value(const std::string& expr, std::vector<double> x = {1, 2, 3}) {
  std::string t = wrap("my_model = " + expr + ";");
  PointResult plain = evalAt(t, x, {0.0}, false);
  PointResult opt = evalAt(t, x, {0.0}, true);
  EXPECT_EQ(plain.status, EvalStatus::Ok) << expr << ": " << plain.error;
  EXPECT_EQ(opt.status, EvalStatus::Ok) << expr << ": " << opt.error;
  EXPECT_EQ(plain.value, opt.value) << expr;
  return plain.value;
}

double rOr(double a, double b) { return a + b + std::sqrt(a * a + b * b); }
double rAnd(double a, double b) { return a + b - std::sqrt(a * a + b * b); }

}  // namespace

TEST(Lower, PrecedenceQuirks) {
  EXPECT_EQ(value("-x[1]^2 - x[2]^2"), -3.0);  // (-x)^2, not -(x^2)
  EXPECT_EQ(value("-x[3]^2"), 9.0);
  EXPECT_EQ(value("1 - x[3]^2"), -8.0);
  EXPECT_EQ(value("2^3^2"), 64.0);
  EXPECT_DOUBLE_EQ(value("x[1] | x[2] & x[3]"), rAnd(rOr(1, 2), 3));
  EXPECT_DOUBLE_EQ(value("x[1] | x[2] - 1"), rOr(1, 2) - 1);
  EXPECT_DOUBLE_EQ(value("x[1] + x[2] | x[3]"), rOr(3, 3));
  EXPECT_DOUBLE_EQ(value("x[1] | x[2] * 2"), rOr(1, 4));
  EXPECT_DOUBLE_EQ(value("~x[1] | x[2]"), rOr(-1, 2));
  EXPECT_DOUBLE_EQ(value("x[1] @ x[2]"), rAnd(1, 2));
  EXPECT_DOUBLE_EQ(value("x[1] \\ x[2]"), 1 - 2 - std::sqrt(5.0));
  EXPECT_EQ(value("- -x[1]"), 1.0);
  EXPECT_EQ(value("x[2] / x[1] * x[3]"), 6.0);
  EXPECT_EQ(value("x[1.6] + 10*x[2.5]"), 32.0);  // HF_round of the index
}

TEST(Lower, CommentAfterOperand) {
  EXPECT_EQ(evalAt(wrap("b = 3; c = 1; v = b--c\n; my_model = v;"), {0, 0, 0}).value, 3.0);
}

TEST(Lower, ConditionsAndLoops) {
  auto cond = [](const std::string& c, std::vector<double> x = {1, 2, 3}) {
    return evalAt(wrap("v = 0; if " + c + " then v = 1; endif; my_model = v;"), x).value;
  };
  EXPECT_EQ(cond("1 > 2 and 1 > 2 or 3 > 2"), 1.0);
  EXPECT_EQ(cond("3 > 2 or 1 > 2 and 1 > 2"), 0.0);
  EXPECT_EQ(cond("not x[1] > 2", {5, 0, 0}), 0.0);
  EXPECT_EQ(cond("1 < 2 < 3"), 1.0);
  EXPECT_EQ(cond("x[1] = 1.0000001"), 1.0);  // within EPS
  EXPECT_EQ(cond("x[1] /= 1.0000001"), 0.0);
  EXPECT_EQ(cond("x[1]", {0.0000001, 0, 0}), 0.0);  // truth is |v| >= EPS
  std::string ifelse = wrap("if x[1] > 0 then v = 1; else v = -1; endif; my_model = v;");
  EXPECT_EQ(evalAt(ifelse, {2, 0, 0}).value, 1.0);
  EXPECT_EQ(evalAt(ifelse, {-2, 0, 0}).value, -1.0);
  std::string loop = wrap(
      "sm = 0; i = 1; while i <= x[1] loop j = 1; while (j <= i) loop sm = sm + 1; "
      "j = j + 1; endloop; i = i + 1; endloop; my_model = sm;");
  EXPECT_EQ(evalAt(loop, {3, 0, 0}).value, 6.0);
  EXPECT_EQ(evalAt(loop, {4, 0, 0}).value, 10.0);
}

TEST(Lower, LoopCapStopsRunawayLoops) {
  CompileOptions o;
  o.loopCap = 50;
  CompiledModel m =
      compileSource(wrap("v = 0; while 1 loop v = v + 1; endloop; my_model = v;"), "t.hf", o);
  ASSERT_TRUE(m.ok) << errors(m);
  PointEvaluator ev(m.program);
  std::vector<double> x = {0, 0, 0}, a = {0};
  EXPECT_EQ(ev.eval(x, a).status, EvalStatus::LoopCap);
}

TEST(Lower, RunTimeErrorsAreReported) {
  EXPECT_EQ(evalAt(wrap("my_model = 1/x[1];"), {0, 0, 0}).status, EvalStatus::DomainError);
  EXPECT_EQ(evalAt(wrap("my_model = x[4];"), {1, 1, 1}).status, EvalStatus::DomainError);
  EXPECT_EQ(evalAt(wrap("i = x[1]; my_model = x[i];"), {7, 1, 1}).status, EvalStatus::DomainError);
  EXPECT_EQ(evalAt(wrap("i = x[1]; my_model = x[i];"), {2, 5, 1}).value, 5.0);
  // Assigned only in an untaken branch: uninitialised read.
  EXPECT_EQ(evalAt(wrap("if x[1] > 0 then v = 1; endif; my_model = v;"), {-1, 0, 0}).status,
            EvalStatus::DomainError);
  EXPECT_EQ(evalAt(wrap("v = v + 1; my_model = v;"), {0, 0, 0}).status, EvalStatus::DomainError);
  EXPECT_EQ(evalAt(wrap("array c[2]; c[1] = 1; my_model = c[2];"), {0, 0, 0}).status,
            EvalStatus::DomainError);
}

TEST(Lower, ArraysAndParameters) {
  std::string t =
      "my_model(x[3], a[3]) { array c[3]; c = [1, -2, +3]; i = 1; c[i+1] = c[2] * 10; "
      "my_model = c[1] + c[2] + c[3] + a[2] * 1000 + a[x[1]] * 100000; }";
  PointResult r = evalAt(t, {3, 0, 0}, {5, 7, 9});
  ASSERT_EQ(r.status, EvalStatus::Ok) << r.error;
  EXPECT_EQ(r.value, 1 - 20 + 3 + 7000 + 900000);
}

TEST(Lower, AttributesStartFromZeroAtEveryPoint) {
  std::string t =
      "my_model(x[3], a[1], s[3]) { if x[1] > 0 then s[1] = 7; endif; s[3] = s[3] + 1; my_model = "
      "s[1]; }";
  CompiledModel m = build(t);
  ASSERT_TRUE(m.ok) << errors(m);
  PointEvaluator ev(m.program);
  std::vector<double> a = {0}, p1 = {1, 0, 0}, p2 = {-1, 0, 0};
  PointResult r1 = ev.eval(p1, a);
  PointResult r2 = ev.eval(p2, a);
  EXPECT_EQ(r1.value, 7.0);
  EXPECT_EQ(r2.value, 0.0);
  ASSERT_EQ(r2.attrs.size(), 3u);
  EXPECT_EQ(r2.attrs[0], 0.0);
  EXPECT_EQ(r2.attrs[2], 1.0);
  PointResult lit =
      evalAt("my_model(x[3], a[1], s[2]) { s = [1, 2]; my_model = s[2]; }", {0, 0, 0});
  EXPECT_EQ(lit.value, 2.0);
  EXPECT_EQ(lit.attrs, (std::vector<double>{1, 2}));
}

TEST(Lower, ObjectCallsCopyArgumentsAndReturnS) {
  std::string t =
      "Mv(x[3], a[2], s[2]) { d = hfShift3D(x, 10, 0, 0); s[2] = a[2]; Mv = x[1] + a[1]; }\n"
      "my_model(x[3], a[1], s[2]) { array p[2]; p = [100, 5]; v = Mv(x, p, s); my_model = v*1000 + "
      "x[1]; }";
  PointResult r = evalAt(t, {1, 0, 0});
  ASSERT_EQ(r.status, EvalStatus::Ok) << r.error;
  EXPECT_EQ(r.value, (1 - 10 + 100) * 1000 + 1);    // the callee's shift is not seen by the caller
  EXPECT_EQ(r.attrs, (std::vector<double>{0, 5}));  // s copied back
  std::string noS =
      "C(x[3], a[1]) { s[1] = 4; C = 1; } my_model(x[3], a[1]) { v = C(x, a); my_model = v + s[1]; "
      "}";
  EXPECT_EQ(evalAt(noS, {0, 0, 0}).value, 5.0);
  std::string twice =
      "Sph(x[3], a[1]) { Sph = a[1]^2 - x[1]^2 - x[2]^2 - x[3]^2; }\n"
      "my_model(x[3], a[1]) { array r[1]; r[1] = 2; my_model = Sph(x, r) + Sph(x, a); }";
  EXPECT_EQ(evalAt(twice, {1, 0, 0}, {3}).value, (4 - 1) + (9 - 1));
}

TEST(Lower, SpaceMapsRewriteTheirArgumentInPlace) {
  EXPECT_EQ(evalAt(wrap("d = hfShift3D(x, 10, 0, 0); my_model = x[1];"), {1, 2, 3}).value, -9.0);
  EXPECT_EQ(
      evalAt(wrap("v = x[1] + hfShift3D(x, 10, 0, 0); my_model = v + x[1];"), {1, 2, 3}).value,
      (1 + 1) + -9.0);
}

TEST(Lower, LibraryCalls) {
  EXPECT_EQ(
      evalAt(wrap("array c[3]; c = [0, 0, 0]; my_model = hfSphere(x, c, 5);"), {1, 2, 0}).value,
      20.0);
  EXPECT_EQ(value("max(x[1], x[2]) + min(x[1], x[2])*10"), 12.0);
  EXPECT_EQ(value("sign(-3)"), 1.0);  // the reference's sign() always returns 1
}

TEST(Lower, IrCarriesSourcePositions) {
  CompiledModel m =
      build("my_model(x[3], a[1])\n{\n  v = x[1] + 1;\n  my_model = sqrt(v);\n}\n", false);
  ASSERT_TRUE(m.ok) << errors(m);
  bool add = false, sqrtAt4 = false;
  for (const Instr& in : m.program.code) {
    if (in.op == Op::Add && in.loc.line == 3 && in.loc.col == 12) add = true;
    if (in.op == Op::Sqrt && in.loc.line == 4) sqrtAt4 = true;
  }
  EXPECT_TRUE(add);
  EXPECT_TRUE(sqrtAt4);
  EXPECT_EQ(verifyProgram(m.program), "");
}

TEST(Lower, SlotRoles) {
  CompiledModel m = build("my_model(x[2], a[1], s[2]) { my_model = x[1]; }", false);
  ASSERT_TRUE(m.ok) << errors(m);
  int xs = 0, ss = 0;
  for (const SlotInfo& s : m.program.slots) {
    xs += s.role == SlotRole::X;
    ss += s.role == SlotRole::S;
  }
  EXPECT_EQ(xs, 2);
  EXPECT_EQ(ss, 2);
  ASSERT_EQ(m.program.attrSlots.size(), 2u);
  EXPECT_EQ(m.program.slots[m.program.attrSlots[1]].name, "s[2]");
}

TEST(Compile, ObjectSelection) {
  std::string t =
      "a1(x[3], a[1]) { a1 = 1; } my_model(x[3], a[1]) { my_model = 2; } zz(x[3], a[1]) { zz = 3; "
      "}";
  EXPECT_EQ(build(t).program.objectName, "my_model");
  EXPECT_EQ(build(t, true, "ZZ").program.objectName, "zz");
  std::string u = "a1(x[3], a[1]) { a1 = 1; } other(x[3], a[1]) { other = 2; }";
  EXPECT_EQ(build(u).program.objectName, "a1");
  CompiledModel bad = build(u, true, "nope");
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(errors(bad).find("objects: a1, other"), std::string::npos) << errors(bad);
}

TEST(Compile, DiagnosticsFormat) {
  CompiledModel m = compileSource("my_model(x[3], a[1])\n{\n  my_model = 1 +;\n}\n", "bad.hf");
  EXPECT_FALSE(m.ok);
  ASSERT_FALSE(m.diagnostics.empty());
  EXPECT_EQ(formatDiagnostic(m.diagnostics[0]),
            "bad.hf:3:17: error: expression expected\n    my_model = 1 +;\n                  ^\n");
  CompiledModel f = compileFile("/nonexistent/model.hf");
  EXPECT_FALSE(f.ok);
  ASSERT_FALSE(f.diagnostics.empty());
}

TEST(Compile, HugeInliningIsRejected) {
  // Each object calls the previous one twice: 2^40 inlined copies without a budget.
  std::string t = "o0(x[3], a[1]) { o0 = x[1]; }\n";
  for (int i = 1; i <= 40; ++i) {
    std::string n = std::to_string(i), p = std::to_string(i - 1);
    t.append("o").append(n).append("(x[3], a[1]) { o").append(n).append(" = o").append(p);
    t.append("(x, a) + o").append(p).append("(x, a); }\n");
  }
  CompileOptions o;
  o.objectName = "o40";
  CompiledModel m = compileSource(t, "t.hf", o);
  EXPECT_FALSE(m.ok);
}
