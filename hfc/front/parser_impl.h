// Internal: the Parser class shared by parser.cpp (objects, declarations, statements) and
// parser_expr.cpp (expressions, conditions, calls). Errors unwind to the statement level
// with a ParseAbort after being reported once.
#pragma once

#include <map>
#include <set>
#include <string>

#include "hfc/front/parser.h"

namespace hfc::detail {

struct ParseAbort {};

class Parser {
 public:
  Parser(const std::vector<Token>& toks, DiagSink& d, const FunctionSignatures& f,
         const ParseLimits& l)
      : toks_(toks), diags_(d), functions_(f), limits_(l) {}
  Module run();

 private:
  // ---- tokens
  const Token& cur() const { return toks_[pos_]; }
  const Token& peekTok(int k = 1) const {
    size_t p = pos_ + k;
    return p < toks_.size() ? toks_[p] : toks_.back();
  }
  Tok kind() const { return cur().kind; }
  void next() {
    if (pos_ + 1 < toks_.size()) ++pos_;
  }
  [[noreturn]] void fail(const std::string& message);  // at the current token
  [[noreturn]] void failAt(SourceLoc loc, const std::string& message);
  void expect(Tok k, const std::string& message);  // consumes it
  void syncToSemicolon();                          // skip past the next ';' (stops at '}' / end)
  void syncPastBlock();                            // skip past the matching endif/endloop ';'

  // ---- program structure (parser.cpp)
  void parseObject();
  bool parseHeader(ObjectDecl& obj);
  int parseSize(const char* what);
  void parseArrayDecls(ObjectDecl& obj);
  void parseBody(ObjectDecl& obj);
  std::vector<StmtId> parseStatements(int depth);
  bool atStatementStart() const;
  StmtId parseStatement(int depth);
  StmtId parseIf(int depth);
  StmtId parseWhile(int depth);
  StmtId parseArrayAssign(ArrayRef arr);
  StmtId parseScalarAssign();
  std::vector<double> parseLiteral(int size);

  // ---- expressions (parser_expr.cpp)
  ExprId parseExpr();
  ExprId parseTerm();
  ExprId parsePower();
  ExprId parsePrimary();
  ExprId parseName();
  ExprId parseElement(ArrayRef arr);
  ExprId parseLibCall();
  ExprId parseObjCall(int callee);
  ArrayRef parseArrayArg(bool forLibrary);
  ExprId parseCond();
  ExprId parseCompare();
  ExprId parseBoolPrimary();
  ExprId addExpr(Expr e);
  ExprId binary(ExprKind k, char op, SourceLoc loc, ExprId a, ExprId b);
  int arraySize(const ArrayRef& r) const;
  std::string arrayName(const ArrayRef& r) const;

  struct Nest {  // recursion guard
    Parser& p;
    explicit Nest(Parser& parser) : p(parser) {
      if (++p.nesting_ > p.limits_.maxNesting) p.fail("expression or statement nested too deeply");
    }
    ~Nest() { --p.nesting_; }
  };

  const std::vector<Token>& toks_;
  DiagSink& diags_;
  const FunctionSignatures& functions_;
  ParseLimits limits_;
  size_t pos_ = 0;
  int nesting_ = 0;
  Module m_;
  ObjectDecl* obj_ = nullptr;            // object being parsed
  std::map<std::string, int> scalars_;   // of obj_
  std::map<std::string, int> arrays_;    // of obj_
  std::map<std::string, int> callable_;  // objects parsed so far
  std::set<std::string> objectNames_;    // of m_.objects (the uniqueness check)
};

}  // namespace hfc::detail
