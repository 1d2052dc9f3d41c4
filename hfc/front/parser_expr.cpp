// Parser, expressions: the original's precedence (HF_Get_Expression > HF_For_Sum >
// HF_For_Mult > HF_For_Power): level 1 `+ - | & \ @`, level 2 `* /`, level 3 `^`, all
// left-associative; prefix `+ - ~` apply to one primary. Conditions: `and`/`or` one level,
// comparisons, `not` on one boolean primary, '(' always opens a boolean parenthesis.
#include "hfc/front/parser_impl.h"

namespace hfc::detail {

ExprId Parser::addExpr(Expr e) {
  // depth = the recursion a consumer needs when it walks left operand chains iteratively
  // (as the lowering does): a long chain `t1 | t2 | ... | tn` stays shallow.
  const bool chain =
      e.kind == ExprKind::Binary || e.kind == ExprKind::Compare || e.kind == ExprKind::Logic;
  int d = 0;
  if (e.a != kNoNode) d = std::max(d, m_.exprs[e.a].depth - (chain ? 1 : 0));
  if (e.b != kNoNode) d = std::max(d, m_.exprs[e.b].depth);
  for (const CallArg& c : e.args)
    if (!c.isArray && c.expr != kNoNode) d = std::max(d, m_.exprs[c.expr].depth);
  e.depth = d + 1;
  if (e.depth > limits_.maxExprDepth)
    failAt(e.loc, "expression too long or too deeply nested (more than " +
                      std::to_string(limits_.maxExprDepth) + " levels)");
  m_.exprs.push_back(std::move(e));
  return static_cast<ExprId>(m_.exprs.size() - 1);
}

ExprId Parser::binary(ExprKind k, char op, SourceLoc loc, ExprId a, ExprId b) {
  Expr e;
  e.kind = k;
  e.op = op;
  e.loc = loc;
  e.a = a;
  e.b = b;
  return addExpr(std::move(e));
}

int Parser::arraySize(const ArrayRef& r) const {
  switch (r.kind) {
    case ArrayRef::Kind::X: return obj_->xDim;
    case ArrayRef::Kind::A: return obj_->aDim;
    case ArrayRef::Kind::S: return obj_->sDim;
    case ArrayRef::Kind::Local: return obj_->arrays[r.local].size;
  }
  return 0;
}

std::string Parser::arrayName(const ArrayRef& r) const {
  switch (r.kind) {
    case ArrayRef::Kind::X: return "x";
    case ArrayRef::Kind::A: return "a";
    case ArrayRef::Kind::S: return "s";
    case ArrayRef::Kind::Local: return obj_->arrays[r.local].name;
  }
  return "?";
}

static char level1Op(Tok t) {
  switch (t) {
    case Tok::Plus: return '+';
    case Tok::Minus: return '-';
    case Tok::Bar: return '|';
    case Tok::Amp: return '&';
    case Tok::Backslash: return '\\';
    case Tok::At: return '@';
    default: return 0;
  }
}

ExprId Parser::parseExpr() {
  ExprId l = parseTerm();
  while (char op = level1Op(kind())) {
    SourceLoc loc = cur().loc;
    next();
    ExprId r = parseTerm();
    l = binary(ExprKind::Binary, op, loc, l, r);
  }
  return l;
}

ExprId Parser::parseTerm() {
  ExprId l = parsePower();
  while (kind() == Tok::Star || kind() == Tok::Slash) {
    char op = kind() == Tok::Star ? '*' : '/';
    SourceLoc loc = cur().loc;
    next();
    ExprId r = parsePower();
    l = binary(ExprKind::Binary, op, loc, l, r);
  }
  return l;
}

ExprId Parser::parsePower() {
  ExprId l = parsePrimary();
  while (kind() == Tok::Caret) {
    SourceLoc loc = cur().loc;
    next();
    ExprId r = parsePrimary();
    l = binary(ExprKind::Binary, '^', loc, l, r);
  }
  return l;
}

ExprId Parser::parsePrimary() {
  Nest guard(*this);
  Expr e;
  e.loc = cur().loc;
  switch (kind()) {
    case Tok::Plus:
    case Tok::Minus:
    case Tok::Tilde: {
      e.kind = ExprKind::Unary;
      e.op = kind() == Tok::Plus ? '+' : kind() == Tok::Minus ? '-' : '~';
      next();
      e.a = parsePrimary();
      return addExpr(std::move(e));
    }
    case Tok::Number:
      e.kind = ExprKind::Number;
      e.value = cur().value;
      next();
      return addExpr(std::move(e));
    case Tok::LParen: {
      next();
      ExprId inner = parseExpr();
      expect(Tok::RParen, "right parenthesis ')' expected");
      return inner;
    }
    case Tok::X:
    case Tok::A:
    case Tok::S: {
      ArrayRef r;
      r.kind = kind() == Tok::X   ? ArrayRef::Kind::X
               : kind() == Tok::A ? ArrayRef::Kind::A
                                  : ArrayRef::Kind::S;
      r.loc = cur().loc;
      next();
      return parseElement(r);
    }
    case Tok::Ident: return parseName();
    case Tok::Function: return parseLibCall();
    case Tok::String: fail("a string is not allowed here (no function takes a string argument)");
    case Tok::KwXor: fail("\"xor\" is reserved and not an operator of HyperFun");
    default: fail("expression expected");
  }
}

ExprId Parser::parseElement(ArrayRef arr) {
  Expr e;
  e.kind = ExprKind::Element;
  e.loc = arr.loc;
  e.array = arr;
  expect(Tok::LBracket, "left bracket '[' expected: '" + arrayName(arr) + "' is an array");
  e.a = parseExpr();
  expect(Tok::RBracket, "right bracket ']' expected");
  if (arr.kind == ArrayRef::Kind::A) {
    const Expr& idx = m_.exprs[e.a];
    int k = idx.kind == ExprKind::Number ? hfRound(idx.value) : 0;
    if (k < 1 || k > obj_->aDim) obj_->aNeedsSlots = true;
  }
  return addExpr(std::move(e));
}

ExprId Parser::parseName() {
  const std::string name = cur().text;
  SourceLoc loc = cur().loc;
  if (auto it = scalars_.find(name); it != scalars_.end()) {
    Expr e;
    e.kind = ExprKind::Scalar;
    e.loc = loc;
    e.var = it->second;
    e.name = name;
    next();
    return addExpr(std::move(e));
  }
  if (auto it = arrays_.find(name); it != arrays_.end()) {
    ArrayRef r;
    r.kind = ArrayRef::Kind::Local;
    r.local = it->second;
    r.loc = loc;
    next();
    return parseElement(r);
  }
  if (auto it = callable_.find(name); it != callable_.end()) return parseObjCall(it->second);
  if (obj_ && name == obj_->name)
    fail("unassigned identificator used in expression: '" + name +
         "' is the object being defined (no recursion)");
  fail("unassigned identificator used in expression: '" + name +
       "' is not assigned before this point (nor an earlier object)");
}

ArrayRef Parser::parseArrayArg(bool forLibrary) {
  ArrayRef r;
  r.loc = cur().loc;
  switch (kind()) {
    case Tok::X: r.kind = ArrayRef::Kind::X; break;
    case Tok::A: r.kind = ArrayRef::Kind::A; break;
    case Tok::S: r.kind = ArrayRef::Kind::S; break;
    case Tok::Ident: {
      auto it = arrays_.find(cur().text);
      if (it == arrays_.end())
        fail("only array name expected: '" + cur().text + "' is not an array");
      r.kind = ArrayRef::Kind::Local;
      r.local = it->second;
      break;
    }
    default:
      fail(forLibrary ? "error in argument in function call: an array name (x, a, s or a local "
                        "array) expected"
                      : "only array name expected (x, a, s or a local array)");
  }
  next();
  if (kind() == Tok::LBracket) fail("',' expected: pass the whole array by its bare name");
  return r;
}

ExprId Parser::parseLibCall() {
  Expr e;
  e.kind = ExprKind::LibCall;
  e.loc = cur().loc;
  e.name = cur().text;
  std::vector<ArgKind> params;
  if (!functions_ || !functions_(e.name, &params)) fail("unknown function '" + e.name + "'");
  next();
  expect(Tok::LParen, "left parenthesis '(' expected after function '" + e.name + "'");
  const std::string arity = e.name + " takes " + std::to_string(params.size()) + " argument" +
                            (params.size() == 1 ? "" : "s");
  for (size_t i = 0; i < params.size(); ++i) {
    if (i > 0) {
      if (kind() != Tok::Comma) fail("',' expected: " + arity);
      next();
    }
    CallArg a;
    if (params[i] == ArgKind::Array) {
      a.isArray = true;
      a.array = parseArrayArg(true);
      if (a.array.kind == ArrayRef::Kind::A) obj_->aNeedsSlots = true;
    } else {
      if (kind() == Tok::RParen) fail("expression expected: " + arity);
      a.expr = parseExpr();
    }
    e.args.push_back(a);
  }
  if (kind() != Tok::RParen) fail("right parenthesis ')' expected: " + arity);
  next();
  return addExpr(std::move(e));
}

// Object(xarr, aarr[, sarr]): bare array names whose sizes equal the callee's dimensions.
ExprId Parser::parseObjCall(int callee) {
  const ObjectDecl& c = m_.objects[callee];
  Expr e;
  e.kind = ExprKind::ObjCall;
  e.loc = cur().loc;
  e.object = callee;
  e.name = c.name;
  next();
  expect(Tok::LParen, "left parenthesis '(' expected: '" + c.name + "' is an object, call it as " +
                          c.name + "(x, a) or " + c.name + "(x, a, s)");
  const char* role[3] = {"x", "a", "s"};
  const int want[3] = {c.xDim, c.aDim, c.sDim};
  for (int i = 0; i < 3; ++i) {
    if (i == 2) {
      if (kind() == Tok::RParen) {
        if (c.sDim != 1)
          fail("wrong number of items in array: object '" + c.name + "' has s[" +
               std::to_string(c.sDim) + "], pass an s array of that size as third argument");
        break;
      }
    }
    if (i > 0) {
      if (kind() != Tok::Comma) fail("',' expected");
      next();
    }
    CallArg a;
    a.isArray = true;
    SourceLoc at = cur().loc;
    a.array = parseArrayArg(false);
    if (i == 2 && a.array.kind == ArrayRef::Kind::A) obj_->aNeedsSlots = true;  // written back
    int have = arraySize(a.array);
    if (have != want[i])
      failAt(at, "wrong number of items in array: '" + arrayName(a.array) + "' has " +
                     std::to_string(have) + " items, object '" + c.name + "' expects " + role[i] +
                     "[" + std::to_string(want[i]) + "]");
    e.args.push_back(a);
  }
  expect(Tok::RParen, "right parenthesis ')' expected");
  return addExpr(std::move(e));
}

// ---- conditions
ExprId Parser::parseCond() {
  ExprId l = parseCompare();
  while (kind() == Tok::KwAnd || kind() == Tok::KwOr) {
    char op = kind() == Tok::KwAnd ? '&' : '|';
    SourceLoc loc = cur().loc;
    next();
    ExprId r = parseCompare();
    l = binary(ExprKind::Logic, op, loc, l, r);
  }
  return l;
}

static char compareOp(Tok t) {
  switch (t) {
    case Tok::Less: return '<';
    case Tok::LessEq: return 'l';
    case Tok::Greater: return '>';
    case Tok::GreaterEq: return 'g';
    case Tok::Assign: return '=';
    case Tok::NotEq: return 'n';
    default: return 0;
  }
}

ExprId Parser::parseCompare() {
  ExprId l = parseBoolPrimary();
  while (char op = compareOp(kind())) {
    SourceLoc loc = cur().loc;
    next();
    ExprId r = parseBoolPrimary();
    l = binary(ExprKind::Compare, op, loc, l, r);
  }
  return l;
}

ExprId Parser::parseBoolPrimary() {
  Nest guard(*this);
  if (kind() == Tok::KwNot) {
    Expr e;
    e.kind = ExprKind::Not;
    e.loc = cur().loc;
    next();
    e.a = parseBoolPrimary();
    return addExpr(std::move(e));
  }
  if (kind() == Tok::LParen) {
    // Always a boolean parenthesis, as in the original: `(x+1)*2 > 3` is an error.
    next();
    ExprId inner = parseCond();
    expect(Tok::RParen,
           "right parenthesis ')' expected (a condition may not start with a "
           "parenthesised arithmetic term: write 2*(x+1) > 3, not (x+1)*2 > 3)");
    return inner;
  }
  return parseExpr();
}

}  // namespace hfc::detail
