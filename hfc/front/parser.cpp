// Parser, program level: objects, headers, array declarations, statements, recovery.
#include <cmath>

#include "hfc/front/parser_impl.h"

namespace hfc {

int hfRound(double d) {
  if (!(d == d)) return 0;
  if (d > 2e9) return 2000000000;
  if (d < -2e9) return -2000000000;
  double c = std::ceil(d);
  return static_cast<int>((c - d > 0.5) ? (c - 1) : c);
}

namespace detail {

void Parser::failAt(SourceLoc loc, const std::string& message) {
  // A lexical error was already reported at an Illegal token: do not pile a second one on it.
  if (!(cur().kind == Tok::Illegal && loc.line == cur().loc.line && loc.col == cur().loc.col))
    diags_.error(loc, message);
  throw ParseAbort{};
}
void Parser::fail(const std::string& message) { failAt(cur().loc, message); }

void Parser::expect(Tok k, const std::string& message) {
  if (kind() != k) fail(message);
  next();
}

void Parser::syncToSemicolon() {
  while (kind() != Tok::End && kind() != Tok::Semicolon && kind() != Tok::RBrace) next();
  if (kind() == Tok::Semicolon) next();
}

Module Parser::run() {
  while (kind() != Tok::End && !diags_.saturated()) parseObject();
  if (m_.objects.empty() && !diags_.hasErrors())
    diags_.error(cur().loc, "no object defined in the file");
  return std::move(m_);
}

void Parser::parseObject() {
  ObjectDecl obj;
  obj_ = &obj;
  scalars_.clear();
  arrays_.clear();
  size_t start = pos_;
  bool headerOk = parseHeader(obj);
  if (!headerOk) {
    // Recover: skip to the body's '{' if there is one before the next object, else give up
    // on this object (skip to after the next '}').
    while (kind() != Tok::End && kind() != Tok::LBrace && kind() != Tok::RBrace) next();
    if (kind() == Tok::RBrace) {
      next();
      obj_ = nullptr;
      if (pos_ == start) next();
      return;
    }
    if (kind() == Tok::End) {
      obj_ = nullptr;
      return;
    }
    next();  // '{'
  }
  parseBody(obj);
  if (!obj.name.empty() && !callable_.count(obj.name)) {
    callable_[obj.name] = static_cast<int>(m_.objects.size());
  }
  obj_ = nullptr;
  objectNames_.insert(obj.name);
  m_.objects.push_back(std::move(obj));
  if (pos_ == start) next();  // always progress
}

int Parser::parseSize(const char* what) {
  if (kind() != Tok::Number) fail(std::string("real number expected as the size of ") + what);
  double v = cur().value;
  int n = hfRound(v);
  if (n < 1) fail(std::string("array size must be greater than zero (") + what + ")");
  if (n > limits_.maxArraySize)
    fail(std::string("array too large (") + what + ", at most " +
         std::to_string(limits_.maxArraySize) + " elements)");
  next();
  return n;
}

// NAME '(' 'x' '[' NUM ']' ',' 'a' '[' NUM ']' [ ',' 's' '[' NUM ']' ] ')' '{'
bool Parser::parseHeader(ObjectDecl& obj) {
  try {
    obj.loc = cur().loc;
    if (kind() == Tok::Function)
      fail("'" + cur().text + "' is a library function name and cannot name an object");
    if (kind() != Tok::Ident) fail("body (object) name expected");
    obj.name = cur().text;
    // A set, not a scan of the objects so far: a file of many objects stays linear.
    if (objectNames_.count(obj.name))
      diags_.error(cur().loc, "body name is not unique: '" + obj.name + "' is already defined");
    next();
    expect(Tok::LParen, "left parenthesis '(' expected after the object name");
    expect(Tok::X, "\"x\" expected: the header is NAME(x[N], a[M]) or NAME(x[N], a[M], s[K])");
    expect(Tok::LBracket, "left bracket '[' expected");
    obj.xDim = parseSize("x");
    expect(Tok::RBracket, "right bracket ']' expected");
    expect(Tok::Comma, "',' expected");
    expect(Tok::A, "\"a\" expected: the header is NAME(x[N], a[M]) or NAME(x[N], a[M], s[K])");
    expect(Tok::LBracket, "left bracket '[' expected");
    obj.aDim = parseSize("a");
    expect(Tok::RBracket, "right bracket ']' expected");
    if (kind() == Tok::Comma) {
      next();
      expect(Tok::S, "\"s\" expected");
      expect(Tok::LBracket, "left bracket '[' expected");
      obj.sDim = parseSize("s");
      obj.hasS = true;
      expect(Tok::RBracket, "right bracket ']' expected");
    } else if (kind() != Tok::RParen) {
      fail("',' expected");
    }
    expect(Tok::RParen, "right parenthesis ')' expected");
    expect(Tok::LBrace, "left brace '{' expected");
    return true;
  } catch (ParseAbort&) {
    return false;
  }
}

void Parser::parseArrayDecls(ObjectDecl& obj) {
  long total = obj.xDim + obj.aDim + obj.sDim;
  for (const ArrayDecl& d : obj.arrays) total += d.size;
  while (kind() == Tok::KwArray) {
    try {
      next();
      for (;;) {
        ArrayDecl d;
        d.loc = cur().loc;
        if (kind() != Tok::Ident) {
          if (kind() == Tok::X || kind() == Tok::A || kind() == Tok::S || kind() == Tok::Function)
            fail("identifier expected: '" + cur().text + "' is reserved");
          fail("identifier expected");
        }
        d.name = cur().text;
        if (d.name == obj.name) fail("'" + d.name + "' is the object's own name");
        if (arrays_.count(d.name)) fail("array '" + d.name + "' is declared twice");
        next();
        expect(Tok::LBracket, "left bracket '[' expected");
        d.size = parseSize(d.name.c_str());
        total += d.size;
        if (total > limits_.maxObjectSlots) failAt(d.loc, "too many array elements in one object");
        expect(Tok::RBracket, "right bracket ']' expected");
        arrays_[d.name] = static_cast<int>(obj.arrays.size());
        obj.arrays.push_back(d);
        if (kind() != Tok::Comma) break;
        next();
      }
      expect(Tok::Semicolon, "';' expected after the array declaration");
    } catch (ParseAbort&) {
      syncToSemicolon();
    }
  }
}

void Parser::parseBody(ObjectDecl& obj) {
  bool ok = !diags_.hasErrors();
  int errorsBefore = diags_.errorCount();
  parseArrayDecls(obj);
  for (;;) {
    if (diags_.saturated()) return;
    std::vector<StmtId> part = parseStatements(0);
    obj.body.insert(obj.body.end(), part.begin(), part.end());
    if (kind() == Tok::Ident && cur().text == obj.name) break;
    if (kind() == Tok::RBrace || kind() == Tok::End) {
      diags_.error(cur().loc, "body assignment '" +
                                  (obj.name.empty() ? std::string("NAME") : obj.name) +
                                  " = ...;' expected before the end of the object");
      if (kind() == Tok::RBrace) next();
      return;
    }
    if (kind() == Tok::KwArray)
      diags_.error(cur().loc, "array declarations must come before all statements of the body");
    else if (kind() == Tok::X || kind() == Tok::A)
      diags_.error(cur().loc, "body name expected: '" + cur().text +
                                  "' cannot be assigned (only s and local "
                                  "arrays can; x changes only through space-mapping functions)");
    else if (kind() == Tok::Function)
      diags_.error(cur().loc, "body name expected: '" + cur().text +
                                  "' is a library function, not a variable");
    else if (kind() == Tok::KwElse || kind() == Tok::KwEndIf || kind() == Tok::KwEndLoop)
      diags_.error(cur().loc,
                   "body name expected: " + std::string(tokName(kind())) + " without its if/while");
    else if (kind() != Tok::Illegal)
      diags_.error(cur().loc,
                   "body name expected: a statement or '" + obj.name + " = ...;' must come here");
    size_t at = pos_;
    syncToSemicolon();
    if (pos_ == at) next();
  }
  // The body assignment: NAME '=' expr ';' '}'
  try {
    SourceLoc nameLoc = cur().loc;
    next();
    expect(Tok::Assign, "assign mark '=' expected");
    obj.resultLoc = nameLoc;
    obj.result = parseExpr();
    expect(Tok::Semicolon, "';' expected after the body assignment");
    if (kind() != Tok::RBrace)
      fail("right brace '}' expected: the body assignment '" + obj.name +
           " = ...;' must be the last statement");
    next();
  } catch (ParseAbort&) {
    // Skip to the end of this object.
    while (kind() != Tok::End && kind() != Tok::RBrace) next();
    if (kind() == Tok::RBrace) next();
  }
  obj.complete = ok && diags_.errorCount() == errorsBefore;
}

bool Parser::atStatementStart() const {
  switch (kind()) {
    case Tok::KwIf:
    case Tok::KwWhile:
    case Tok::S: return true;
    case Tok::Ident: return obj_ && cur().text != obj_->name;
    default: return false;
  }
}

std::vector<StmtId> Parser::parseStatements(int depth) {
  std::vector<StmtId> out;
  while (atStatementStart() && !diags_.saturated()) {
    size_t at = pos_;
    StmtId s = parseStatement(depth);
    if (s != kNoNode) out.push_back(s);
    if (pos_ == at) next();
  }
  return out;
}

// After an error inside an if/while statement: skip to the end of that statement (its
// matching endif/endloop and ';'), so its remaining body does not cascade into more errors.
void Parser::syncPastBlock() {
  int open = 1;
  while (kind() != Tok::End && kind() != Tok::RBrace) {
    Tok k = kind();
    if (k == Tok::KwIf || k == Tok::KwWhile) ++open;
    next();
    if (k == Tok::KwEndIf || k == Tok::KwEndLoop) {
      if (--open == 0) {
        if (kind() == Tok::Semicolon) next();
        return;
      }
    }
  }
}

StmtId Parser::parseStatement(int depth) {
  const size_t start = pos_;
  const bool block = kind() == Tok::KwIf || kind() == Tok::KwWhile;
  try {
    if (depth > limits_.maxNesting) fail("if/while statements nested too deeply");
    switch (kind()) {
      case Tok::KwIf: return parseIf(depth);
      case Tok::KwWhile: return parseWhile(depth);
      case Tok::S: {
        ArrayRef r;
        r.kind = ArrayRef::Kind::S;
        r.loc = cur().loc;
        next();
        return parseArrayAssign(r);
      }
      default: break;
    }
    auto it = arrays_.find(cur().text);
    if (it != arrays_.end()) {
      ArrayRef r;
      r.kind = ArrayRef::Kind::Local;
      r.local = it->second;
      r.loc = cur().loc;
      next();
      return parseArrayAssign(r);
    }
    return parseScalarAssign();
  } catch (ParseAbort&) {
    // A block whose header failed: skip the whole block. (Errors inside its body were
    // recovered there, so an abort that reaches here is in the header or its terminator.)
    if (block && pos_ >= start) {
      Tok k = kind();
      if (k == Tok::KwEndIf || k == Tok::KwEndLoop) {
        next();
        if (kind() == Tok::Semicolon) next();
      } else {
        syncPastBlock();
      }
    } else {
      syncToSemicolon();
    }
    return kNoNode;
  }
}

StmtId Parser::parseIf(int depth) {
  Stmt s;
  s.kind = StmtKind::If;
  s.loc = cur().loc;
  next();
  s.cond = parseCond();
  expect(Tok::KwThen, "reserved word \"then\" expected");
  // Nested statement errors are recovered inside; the structure itself is checked here.
  s.thenBody = parseStatements(depth + 1);
  if (kind() == Tok::KwElse) {
    next();
    s.hasElse = true;
    s.elseBody = parseStatements(depth + 1);
    expect(Tok::KwEndIf, "reserved word \"endif\" expected");
  } else {
    expect(Tok::KwEndIf, "reserved words \"else\" or \"endif\" expected");
  }
  expect(Tok::Semicolon, "';' expected after \"endif\"");
  m_.stmts.push_back(std::move(s));
  return static_cast<StmtId>(m_.stmts.size() - 1);
}

StmtId Parser::parseWhile(int depth) {
  Stmt s;
  s.kind = StmtKind::While;
  s.loc = cur().loc;
  next();
  s.cond = parseCond();
  expect(Tok::KwLoop, "reserved word \"loop\" expected");
  s.thenBody = parseStatements(depth + 1);
  expect(Tok::KwEndLoop, "reserved word \"endloop\" expected");
  expect(Tok::Semicolon, "';' expected after \"endloop\"");
  m_.stmts.push_back(std::move(s));
  return static_cast<StmtId>(m_.stmts.size() - 1);
}

std::vector<double> Parser::parseLiteral(int size) {
  std::vector<double> v;
  expect(Tok::LBracket,
         "left bracket '[' expected: an array is assigned element by element or by a "
         "literal [c1, ..., cN]");
  for (int i = 0; i < size; ++i) {
    if (i > 0) {
      if (kind() != Tok::Comma)
        fail("',' expected: the literal must list exactly " + std::to_string(size) + " numbers");
      next();
    }
    double sign = 1.0;
    if (kind() == Tok::Minus) {
      sign = -1.0;
      next();
    } else if (kind() == Tok::Plus) {
      next();
    }
    if (kind() != Tok::Number) fail("real number expected (array literals hold numbers only)");
    v.push_back(sign * cur().value);
    next();
  }
  if (kind() != Tok::RBracket)
    fail("right bracket ']' expected: the literal must list exactly " + std::to_string(size) +
         " numbers");
  next();
  return v;
}

StmtId Parser::parseArrayAssign(ArrayRef arr) {
  Stmt s;
  s.loc = arr.loc;
  s.array = arr;
  if (kind() == Tok::LBracket) {
    s.kind = StmtKind::AssignElem;
    next();
    s.index = parseExpr();
    expect(Tok::RBracket, "right bracket ']' expected");
    expect(Tok::Assign, "assign mark '=' expected");
    s.value = parseExpr();
  } else if (kind() == Tok::Assign) {
    s.kind = StmtKind::AssignAll;
    next();
    s.literals = parseLiteral(arraySize(arr));
  } else {
    fail("left bracket '[' or assign mark '=' expected after array '" + arrayName(arr) + "'");
  }
  expect(Tok::Semicolon, "';' expected");
  m_.stmts.push_back(std::move(s));
  return static_cast<StmtId>(m_.stmts.size() - 1);
}

StmtId Parser::parseScalarAssign() {
  Stmt s;
  s.kind = StmtKind::Assign;
  s.loc = cur().loc;
  const std::string name = cur().text;
  // As in the original, the scalar exists from its left-hand side on (so `v = v + 1;` as a
  // first assignment parses, and fails at run time as an uninitialised read).
  auto it = scalars_.find(name);
  if (it == scalars_.end()) {
    it = scalars_.emplace(name, static_cast<int>(obj_->scalars.size())).first;
    obj_->scalars.push_back(name);
  }
  s.var = it->second;
  next();
  expect(Tok::Assign, "assign mark '=' expected");
  s.value = parseExpr();
  expect(Tok::Semicolon, "';' expected");
  m_.stmts.push_back(std::move(s));
  return static_cast<StmtId>(m_.stmts.size() - 1);
}

}  // namespace detail

Module parseModule(const std::vector<Token>& tokens, DiagSink& diags,
                   const FunctionSignatures& functions, const ParseLimits& limits) {
  if (tokens.empty()) return {};
  detail::Parser p(tokens, diags, functions, limits);
  return p.run();
}

}  // namespace hfc
