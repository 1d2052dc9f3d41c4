// The HyperFun AST, resolved by the parser (as the original's parser resolves names while it
// parses): every name is already a scalar, a local array, x/a/s, a library function or an
// earlier object. Nodes live in flat arenas (Module::exprs/stmts) and refer to each other by
// index, so no input, however deep, needs recursive destruction.
#pragma once

#include <string>
#include <vector>

#include "hfc/ir/ir.h"

namespace hfc {

using ExprId = int32_t;
using StmtId = int32_t;
constexpr int32_t kNoNode = -1;

// An array as a whole: x, a, s or a local array of the object.
struct ArrayRef {
  enum class Kind : uint8_t { X, A, S, Local } kind = Kind::X;
  int local = -1;  // index into ObjectDecl::arrays for Local
  SourceLoc loc;
};

enum class ExprKind : uint8_t {
  Number,   // value
  Scalar,   // var = scalar index
  Element,  // arr[a]
  Unary,    // op in "+-~", a
  Binary,   // op in "+-|&\\@*/^", a, b
  Compare,  // op: '<' 'l'(<=) '>' 'g'(>=) '=' 'n'(/=), a, b
  Logic,    // op: '&' (and), '|' (or), a, b
  Not,      // a
  LibCall,  // name, args
  ObjCall,  // object = callee index, arrays = x, a[, s] arguments
  Error,    // placeholder after a reported error
};

struct CallArg {
  bool isArray = false;
  ExprId expr = kNoNode;  // a real argument
  ArrayRef array;         // an array argument
};

struct Expr {
  ExprKind kind = ExprKind::Error;
  char op = 0;
  SourceLoc loc;
  double value = 0.0;
  int var = -1;
  int object = -1;
  ExprId a = kNoNode, b = kNoNode;
  ArrayRef array;
  std::string name;  // LibCall: lower-case function name
  std::vector<CallArg> args;
  int depth = 1;  // nesting depth (left operand chains not counted), bounded by the parser
};

enum class StmtKind : uint8_t {
  Assign,      // var = value
  AssignElem,  // array[index] = value
  AssignAll,   // array = [literals]
  If,          // cond, thenBody, elseBody (hasElse)
  While,       // cond, thenBody
};

struct Stmt {
  StmtKind kind = StmtKind::Assign;
  SourceLoc loc;
  int var = -1;
  ArrayRef array;
  ExprId index = kNoNode, value = kNoNode, cond = kNoNode;
  std::vector<double> literals;
  std::vector<StmtId> thenBody, elseBody;
  bool hasElse = false;
};

struct ArrayDecl {
  std::string name;
  int size = 1;
  SourceLoc loc;
};

struct ObjectDecl {
  std::string name;  // lower case
  SourceLoc loc;
  int xDim = 3, aDim = 1, sDim = 1;
  bool hasS = false;  // s[K] written in the header (else it behaves as s[1])
  std::vector<ArrayDecl> arrays;
  std::vector<std::string> scalars;  // in order of first assignment
  std::vector<StmtId> body;
  ExprId result = kNoNode;  // the body assignment's expression
  SourceLoc resultLoc;
  // a[] must live in variable slots (passed to a library function or indexed dynamically /
  // out of range); otherwise its reads are run-time parameters directly.
  bool aNeedsSlots = false;
  bool complete = false;  // parsed to its closing brace without errors
};

struct Module {
  std::vector<Expr> exprs;
  std::vector<Stmt> stmts;
  std::vector<ObjectDecl> objects;

  // Object selection: `requested` (lower-cased) if given, else "my_model" if present, else
  // the first object. Returns -1 when `requested` names no object (or there are none).
  int selectObject(const std::string& requested) const;
  int findObject(const std::string& lowerName) const;
};

// Indented tree text for --dump ast.
std::string dumpAst(const Module& m);

}  // namespace hfc
