// Parser: structure, precedence (the original's, not the conventional one), conditions,
// name resolution errors on the reference's lines, recovery with several errors, limits.
#include <gtest/gtest.h>

#include "front_test_util.h"

using namespace hfc;
using hfc::test::parseText;

namespace {

std::string wrap(const std::string& body) { return "my_model(x[3], a[1]) { " + body + " }"; }

// Compact prefix form of an expression, for precedence checks.
std::string show(const Module& m, ExprId id) {
  const Expr& e = m.exprs[id];
  switch (e.kind) {
    case ExprKind::Number: {
      char b[32];
      std::snprintf(b, sizeof b, "%g", e.value);
      return b;
    }
    case ExprKind::Scalar: return e.name;
    case ExprKind::Element: {
      std::string r = e.array.kind == ArrayRef::Kind::X ? "x" : "arr";
      r.append("[").append(show(m, e.a)).append("]");
      return r;
    }
    case ExprKind::Unary: return std::string("(") + e.op + show(m, e.a) + ")";
    case ExprKind::Binary:
    case ExprKind::Compare:
    case ExprKind::Logic: {
      std::string r = "(";
      r.append(show(m, e.a))
          .append(" ")
          .append(1, e.op)
          .append(" ")
          .append(show(m, e.b))
          .append(")");
      return r;
    }
    case ExprKind::Not: return "(not " + show(m, e.a) + ")";
    default: return "?";
  }
}

std::string resultOf(const std::string& expr) {
  auto p = parseText(wrap("p = 1; q = 2; r = 3; my_model = " + expr + ";"));
  EXPECT_FALSE(p.diags->hasErrors()) << expr << ": " << p.firstError();
  if (p.module.objects.empty() || p.module.objects[0].result < 0) return "<none>";
  return show(p.module, p.module.objects[0].result);
}

std::string condOf(const std::string& cond) {
  auto p = parseText(wrap("v = 0; if " + cond + " then v = 1; endif; my_model = v;"));
  EXPECT_FALSE(p.diags->hasErrors()) << cond << ": " << p.firstError();
  for (const Stmt& s : p.module.stmts)
    if (s.kind == StmtKind::If) return show(p.module, s.cond);
  return "<none>";
}

int firstErrorLine(const std::string& text) {
  auto p = parseText(text);
  auto lines = p.errorLines();
  return lines.empty() ? 0 : lines[0];
}

}  // namespace

TEST(Parser, PrefixOperatorsBindTighterThanPower) {
  EXPECT_EQ(resultOf("-x[1]^2"), "((-x[1]) ^ 2)");
  EXPECT_EQ(resultOf("-(x[1]^2)"), "(-(x[1] ^ 2))");
  EXPECT_EQ(resultOf("1 - x[1]^2"), "(1 - (x[1] ^ 2))");
  EXPECT_EQ(resultOf("~p | q"), "((~p) | q)");
  EXPECT_EQ(resultOf("- -p"), "(-(-p))");
  EXPECT_EQ(resultOf("+-p"), "(+(-p))");
  EXPECT_EQ(resultOf("2^-p"), "(2 ^ (-p))");
}

TEST(Parser, PowerIsLeftAssociative) { EXPECT_EQ(resultOf("2^3^2"), "((2 ^ 3) ^ 2)"); }

TEST(Parser, SetOperatorsShareTheAdditiveLevel) {
  EXPECT_EQ(resultOf("p | q & r"), "((p | q) & r)");
  EXPECT_EQ(resultOf("p | q - 1"), "((p | q) - 1)");
  EXPECT_EQ(resultOf("p + q | r"), "((p + q) | r)");
  EXPECT_EQ(resultOf("p \\ q @ r"), "((p \\ q) @ r)");
  EXPECT_EQ(resultOf("p | q * 2"), "(p | (q * 2))");
  EXPECT_EQ(resultOf("p / q * r"), "((p / q) * r)");
}

TEST(Parser, Conditions) {
  EXPECT_EQ(condOf("1 > 2 and 1 > 2 or 3 > 2"), "(((1 > 2) & (1 > 2)) | (3 > 2))");
  EXPECT_EQ(condOf("3 > 2 or 1 > 2 and 1 > 2"), "(((3 > 2) | (1 > 2)) & (1 > 2))");
  EXPECT_EQ(condOf("not x[1] > 2"), "((not x[1]) > 2)");
  EXPECT_EQ(condOf("not (x[1] > 2)"), "(not (x[1] > 2))");
  EXPECT_EQ(condOf("1 < 2 < 3"), "((1 < 2) < 3)");
  EXPECT_EQ(condOf("(x[1]+1) > 2"), "((x[1] + 1) > 2)");
  EXPECT_EQ(condOf("2*(x[1]+1) > 3"), "((2 * (x[1] + 1)) > 3)");
  EXPECT_EQ(condOf("x[1]"), "x[1]");
  EXPECT_EQ(condOf("x[1] = 1"), "(x[1] = 1)");
}

TEST(Parser, ConditionMayNotStartWithParenthesisedArithmetic) {
  EXPECT_EQ(firstErrorLine(wrap("v = 0;\nif (x[1]+1)*2 > 3 then v = 1; endif; my_model = v;")), 2);
  EXPECT_EQ(firstErrorLine(wrap("v = 0;\nif ((x[1]+1)*2 > 3) then v = 1; endif; my_model = v;")),
            2);
}

TEST(Parser, ObjectStructure) {
  auto p = parseText(
      "Sph(x[3], a[3]) { Sph = a[1]; }\n"
      "my_model(x[3], a[1], s[2]) { array c[3], d[2.6]; c = [1, -2, +3]; d[1] = 1; d[2] = 2; d[3] "
      "= 3;\n"
      " v = Sph(x, d); s[1] = v; if v > 0 then w = 1; else w = 2; endif;\n"
      " while w < 3 loop w = w + 1; endloop; my_model = v + w; }");
  ASSERT_FALSE(p.diags->hasErrors()) << p.firstError() << " line " << p.errorLines()[0];
  ASSERT_EQ(p.module.objects.size(), 2u);
  const ObjectDecl& m = p.module.objects[1];
  EXPECT_EQ(m.name, "my_model");
  EXPECT_EQ(m.sDim, 2);
  EXPECT_TRUE(m.hasS);
  EXPECT_FALSE(p.module.objects[0].hasS);
  EXPECT_EQ(p.module.objects[0].sDim, 1);
  ASSERT_EQ(m.arrays.size(), 2u);
  EXPECT_EQ(m.arrays[1].size, 3);  // 2.6 rounds to 3
  EXPECT_EQ(m.scalars, (std::vector<std::string>{"v", "w"}));
  EXPECT_EQ(p.module.selectObject(""), 1);
  EXPECT_EQ(p.module.selectObject("SPH"), 0);
  EXPECT_EQ(p.module.selectObject("other"), -1);
  EXPECT_NE(dumpAst(p.module).find("object sph x[3] a[3] s[1] (implicit s)"), std::string::npos);
}

TEST(Parser, FirstObjectIsTheDefaultWithoutMyModel) {
  auto p = parseText("b(x[3], a[1]) { b = 1; } c(x[3], a[1]) { c = 2; }");
  EXPECT_EQ(p.module.selectObject(""), 0);
}

TEST(Parser, ReferenceRejections) {
  // The lines (and here columns) of the original's parse errors.
  struct Case {
    const char* text;
    int line, col;
  } cases[] = {
      {"my_model(x[3], a[1]) { my_model = 1; v = 2; }", 1, 38},
      {"my_model(x[3], a[1]) { array xt[3]; xt = x; my_model = xt[1]; }", 1, 42},
      {"my_model(x[3], a[1]) { array c[3]; c = [1, 2]; my_model = c[1]; }", 1, 45},
      {"my_model(x[3], a[1]) { array c[3]; c = [1, 2, 1+2]; my_model = c[1]; }", 1, 48},
      {"my_model(x[3], a[1]) { ; my_model = 1; }", 1, 24},
      {"my_model(x[3], a[1]) { sin = 1; my_model = sin; }", 1, 24},
      {"my_model(x[3], a[1]) { my_model = 007; }", 1, 35},
      {"my_model(x[3], a[1]) { my_model = 1e05; }", 1, 35},
      {"my_model(x[3], a[1]) { w = v; v = 1; my_model = w; }", 1, 28},
      {"my_model(x[3], a[1]) { s = 1; my_model = s; }", 1, 28},
      {"my_model(x[3], a[1]) { v = 0; if 3 > 2 xor 1 > 2 then v = 1; endif; my_model = v; }", 1,
       40},
      {"Sph(x[3], a[2]) { Sph = a[1]; } my_model(x[3], a[1]) { my_model = Sph(x, a); }", 1, 74},
      {"Col(x[3], a[1], s[3]) { Col = 1; } my_model(x[3], a[1], s[3]) { v = Col(x, a); my_model = "
       "v; }",
       1, 77},
      {"Sphere([x[3], a[1]) { Sphere = 1; }", 1, 8},
      {"my_model(x[3], a[1]) { v = 1; array c[3]; my_model = v; }", 1, 31},
      {"my_model(x[3], a[1]) { x[1] = 2; my_model = 1; }", 1, 24},
      {"my_model(x[3], a[1]) { my_model = my_model; }", 1, 35},
      {"a1(x[3], a[1]) { a1 = 1; } a1(x[3], a[1]) { a1 = 2; }", 1, 28},
      {"my_model(x[3], a[1]) { my_model = b(x, a); } b(x[3], a[1]) { b = 1; }", 1, 35},
      {"my_model(x[3], a[1]) { my_model = max(1); }", 1, 40},
      {"my_model(x[3], a[1]) { my_model = hfsphere(x[1], x, 1); }", 1, 45},
      {"my_model(x[3], a[1]) { v = 1; my_model = hfsphere(x, v, 1); }", 1, 54},
      {"my_model(x[3], a[1]) { if 1 > 0 then my_model = 1; endif; }", 1, 38},
      {"my_model(x[3], a[1]) { array c[0]; my_model = 1; }", 1, 32},
      {"my_model(x[3], a[1]) { array s[3]; my_model = 1; }", 1, 30},
  };
  for (const Case& c : cases) {
    auto p = parseText(c.text);
    ASSERT_TRUE(p.diags->hasErrors()) << c.text;
    const Diagnostic* first = nullptr;
    for (const Diagnostic& d : p.diags->diagnostics())
      if (d.severity == Diagnostic::Severity::Error) {
        first = &d;
        break;
      }
    ASSERT_NE(first, nullptr);
    EXPECT_EQ(first->loc.line, c.line) << c.text << ": " << first->message;
    EXPECT_EQ(first->loc.col, c.col) << c.text << ": " << first->message;
  }
}

TEST(Parser, ScalarExistsFromItsLeftHandSide) {
  // As in the original: parses (the read fails at run time instead).
  auto p = parseText(wrap("v = v + 1; my_model = v;"));
  EXPECT_FALSE(p.diags->hasErrors());
}

TEST(Parser, SeveralErrorsPerFile) {
  auto p = parseText(
      "my_model(x[3], a[1])\n{\n  v = ;\n  w = q;\n  if x[1] > then v = 1; endif;\n  u = 007;\n  "
      "my_model = v;\n}\n");
  EXPECT_EQ(p.errorLines(), (std::vector<int>{3, 4, 5, 6}));
}

TEST(Parser, ErrorsInSeveralObjects) {
  auto p = parseText("a1(x[3], a[1]) {\n a1 = ;\n}\nb1(x[3], a[1]) {\n b1 = zz;\n}\n");
  EXPECT_EQ(p.errorLines(), (std::vector<int>{2, 5}));
}

TEST(Parser, EmptyInputIsAnError) {
  auto p = parseText("-- only a comment\n");
  EXPECT_TRUE(p.diags->hasErrors());
}

TEST(Parser, DeepNestingIsCappedNotCrashing) {
  std::string open(20000, '('), close(20000, ')');
  auto p = parseText(wrap("my_model = " + open + "1" + close + ";"));
  EXPECT_TRUE(p.diags->hasErrors());
  std::string neg(20000, '-');
  for (size_t i = 1; i < neg.size(); i += 2) neg[i] = ' ';
  auto q = parseText(wrap("my_model = " + neg + "1;"));
  EXPECT_TRUE(q.diags->hasErrors());
  std::string ifs;
  for (int i = 0; i < 5000; ++i) ifs += "if 1 then ";
  auto r = parseText(wrap("v = 0; " + ifs + " v = 1; my_model = v;"));
  EXPECT_TRUE(r.diags->hasErrors());
}

TEST(Parser, LongChainsAreFineDeepRightNestingIsBounded) {
  std::string chain = "1";
  for (int i = 0; i < 100000; ++i) chain += "+1";
  auto p = parseText(wrap("my_model = " + chain + ";"));
  EXPECT_FALSE(p.diags->hasErrors()) << p.firstError();  // left chains do not nest
  // Right-nested through parentheses: bounded by the nesting cap.
  std::string nested = "1";
  for (int i = 0; i < 1000; ++i) nested = "1+(" + nested + ")";
  auto q = parseText(wrap("my_model = " + nested + ";"));
  EXPECT_TRUE(q.diags->hasErrors());
  std::string fine = "1";
  for (int i = 0; i < 150; ++i) fine = "1+(" + fine + ")";
  auto r = parseText(wrap("my_model = " + fine + ";"));
  EXPECT_FALSE(r.diags->hasErrors()) << r.firstError();
}

TEST(Parser, ErrorCountIsCapped) {
  std::string body;
  for (int i = 0; i < 1000; ++i) body += "v = ;\n";
  auto p = parseText(wrap(body + "my_model = 1;"));
  EXPECT_LE(p.diags->errorCount(), DiagSink::kMaxErrors + 1);
}

TEST(Parser, HugeArraysAreRejected) {
  auto p = parseText(wrap("array c[1e9]; my_model = 1;"));
  EXPECT_TRUE(p.diags->hasErrors());
  auto q = parseText("m(x[100000000], a[1]) { m = 1; }");
  EXPECT_TRUE(q.diags->hasErrors());
}
