// Lexer: tokens, lower-casing, comments, the reference's number grammar and inexact values,
// CR handling (deviation crlf), positions, lexical errors.
#include <gtest/gtest.h>

#include "front_test_util.h"

using namespace hfc;
using hfc::test::lexText;
using hfc::test::parseText;

namespace {

std::vector<Tok> kinds(const std::vector<Token>& t) {
  std::vector<Tok> k;
  for (const Token& x : t) k.push_back(x.kind);
  return k;
}

}  // namespace

TEST(Lexer, LowerCasesNamesAndReservesWords) {
  auto p = lexText("My_Model X A S SIN hfSphere ARRAY If tHeN xor s1 loop1");
  ASSERT_EQ(p.tokens.size(), 13u);
  EXPECT_EQ(p.tokens[0].kind, Tok::Ident);
  EXPECT_EQ(p.tokens[0].text, "my_model");
  EXPECT_EQ(p.tokens[1].kind, Tok::X);
  EXPECT_EQ(p.tokens[2].kind, Tok::A);
  EXPECT_EQ(p.tokens[3].kind, Tok::S);
  EXPECT_EQ(p.tokens[4].kind, Tok::Function);
  EXPECT_EQ(p.tokens[5].kind, Tok::Function);
  EXPECT_EQ(p.tokens[5].text, "hfsphere");
  EXPECT_EQ(p.tokens[6].kind, Tok::KwArray);
  EXPECT_EQ(p.tokens[7].kind, Tok::KwIf);
  EXPECT_EQ(p.tokens[8].kind, Tok::KwThen);
  EXPECT_EQ(p.tokens[9].kind, Tok::KwXor);
  EXPECT_EQ(p.tokens[10].kind, Tok::Ident);  // s1 is an ordinary name
  EXPECT_EQ(p.tokens[11].kind, Tok::Ident);  // loop1 too
  EXPECT_EQ(p.tokens[12].kind, Tok::End);
}

TEST(Lexer, DoubleMinusIsAComment) {
  auto p = lexText("v = b--c\n;");
  EXPECT_EQ(kinds(p.tokens),
            (std::vector<Tok>{Tok::Ident, Tok::Assign, Tok::Ident, Tok::Semicolon, Tok::End}));
  EXPECT_EQ(p.tokens[3].loc.line, 2);
}

TEST(Lexer, OperatorsAndPositions) {
  auto p = lexText("p /= b <= c >= d\t< e > f ^ | & \\ ~ @");
  std::vector<Tok> want = {Tok::Ident,     Tok::NotEq, Tok::Ident, Tok::LessEq, Tok::Ident,
                           Tok::GreaterEq, Tok::Ident, Tok::Less,  Tok::Ident,  Tok::Greater,
                           Tok::Ident,     Tok::Caret, Tok::Bar,   Tok::Amp,    Tok::Backslash,
                           Tok::Tilde,     Tok::At,    Tok::End};
  EXPECT_EQ(kinds(p.tokens), want);
  EXPECT_EQ(p.tokens[7].loc.col, 18);  // the tab counts as one column
  EXPECT_FALSE(p.diags->hasErrors());
}

TEST(Lexer, NumberValuesFollowTheReferenceAlgorithm) {
  // Verified values of the original scanner (hyperfun-language.md §1).
  EXPECT_EQ(referenceNumberValue("0.12"), 0.1 + 0.02);
  EXPECT_NE(referenceNumberValue("0.12"), 0.12);
  EXPECT_EQ(referenceNumberValue("1.5e2"), 150.00000000000006);
  EXPECT_EQ(referenceNumberValue("0.1e-5"), 9.9999999999999805e-07);
  EXPECT_NE(referenceNumberValue("2.5e-1"), 0.25);
  EXPECT_EQ(referenceNumberValue("5."), 5.0);
  EXPECT_EQ(referenceNumberValue(".5"), 0.5);
  EXPECT_EQ(referenceNumberValue("100"), 100.0);
  // The original accumulates negative multi-digit exponents as -3*10+5: 1e-35 is 1e-25.
  EXPECT_NEAR(referenceNumberValue("1e-35"), 1e-25, 1e-35);
}

TEST(Lexer, NumberGrammar) {
  for (const char* ok : {"5.", ".5", "1.e5", "1E+2", "0.5", "0", "1.5e-3"}) {
    auto p = lexText(ok);
    EXPECT_EQ(p.tokens[0].kind, Tok::Number) << ok;
    EXPECT_FALSE(p.diags->hasErrors()) << ok;
  }
  for (const char* bad : {"007", "1e05", "1e0", "1e", "00.5", "."}) {
    auto p = lexText(bad);
    EXPECT_EQ(p.tokens[0].kind, Tok::Illegal) << bad;
    EXPECT_TRUE(p.diags->hasErrors()) << bad;
  }
}

TEST(Lexer, CarriageReturnIsAcceptedWithCrlfWarning) {
  auto p = parseText("m(x[3], a[1])\r\n{\r\n m = 1;\r\n}\r\n");
  EXPECT_FALSE(p.diags->hasErrors());
  int warnings = 0;
  for (const Diagnostic& d : p.diags->diagnostics())
    if (d.severity == Diagnostic::Severity::Warning &&
        d.message.find("[crlf]") != std::string::npos)
      ++warnings;
  EXPECT_EQ(warnings, 1);  // once per file
  ASSERT_EQ(p.module.objects.size(), 1u);
}

TEST(Lexer, LexicalErrors) {
  auto p = lexText("v = $ ;");
  EXPECT_TRUE(p.diags->hasErrors());
  EXPECT_EQ(p.tokens[2].kind, Tok::Illegal);
  std::string longName(300, 'q');
  auto q = parseText(longName);
  EXPECT_EQ(q.tokens[0].kind, Tok::Illegal);
  auto r = parseText("\"unterminated\n");
  EXPECT_EQ(r.tokens[0].kind, Tok::Illegal);
  auto s = parseText("\"ok\"");
  EXPECT_EQ(s.tokens[0].kind, Tok::String);
  EXPECT_EQ(s.tokens[0].text, "ok");
}

TEST(Lexer, TokenDump) {
  auto p = parseText("v = 1.5e2;");
  std::string d = dumpTokens(p.tokens);
  EXPECT_NE(d.find("1:1 identifier v"), std::string::npos);
  EXPECT_NE(d.find("1:5 number 1.5e2 = 150.00000000000006"), std::string::npos);
}

TEST(Diagnostics, FormatWithSourceLineAndCaret) {
  Diagnostic d;
  d.file = "m.hf";
  d.loc = {3, 5};
  d.message = "expression expected";
  d.sourceLine = "\tv = ;";
  EXPECT_EQ(formatDiagnostic(d), "m.hf:3:5: error: expression expected\n  \tv = ;\n  \t   ^\n");
}
