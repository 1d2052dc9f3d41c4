// Module helpers: object selection and the --dump ast text (an indented tree).
#include <cstdio>

#include "hfc/front/ast.h"

namespace hfc {

int Module::findObject(const std::string& lowerName) const {
  for (size_t i = 0; i < objects.size(); ++i)
    if (objects[i].name == lowerName) return static_cast<int>(i);
  return -1;
}

int Module::selectObject(const std::string& requested) const {
  if (objects.empty()) return -1;
  if (!requested.empty()) {
    std::string lower;
    for (char c : requested) lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return findObject(lower);
  }
  int m = findObject("my_model");
  return m >= 0 ? m : 0;
}

namespace {

class Dumper {
 public:
  Dumper(const Module& m) : m_(m) {}
  std::string out;

  void object(const ObjectDecl& o) {
    out += "object " + o.name + " x[" + std::to_string(o.xDim) + "] a[" + std::to_string(o.aDim) +
           "] s[" + std::to_string(o.sDim) + "]" + (o.hasS ? "" : " (implicit s)") + "  @" +
           loc(o.loc) + "\n";
    for (const ArrayDecl& d : o.arrays)
      out += "  array " + d.name + "[" + std::to_string(d.size) + "]\n";
    obj_ = &o;
    for (StmtId s : o.body) stmt(s, 1);
    out += "  result =\n";
    if (o.result != kNoNode) expr(o.result, 2);
  }

 private:
  static std::string loc(SourceLoc l) {
    return std::to_string(l.line) + ":" + std::to_string(l.col);
  }
  static std::string pad(int d) { return std::string(2 * d, ' '); }
  std::string arr(const ArrayRef& r) const {
    switch (r.kind) {
      case ArrayRef::Kind::X: return "x";
      case ArrayRef::Kind::A: return "a";
      case ArrayRef::Kind::S: return "s";
      case ArrayRef::Kind::Local: return obj_->arrays[r.local].name;
    }
    return "?";
  }

  void stmt(StmtId id, int d) {
    const Stmt& s = m_.stmts[id];
    switch (s.kind) {
      case StmtKind::Assign:
        out += pad(d) + "assign " + obj_->scalars[s.var] + "  @" + loc(s.loc) + "\n";
        expr(s.value, d + 1);
        break;
      case StmtKind::AssignElem:
        out += pad(d) + "assign " + arr(s.array) + "[]  @" + loc(s.loc) + "\n";
        expr(s.index, d + 1);
        expr(s.value, d + 1);
        break;
      case StmtKind::AssignAll: {
        out += pad(d) + "assign " + arr(s.array) + " = [";
        char buf[40];
        for (size_t i = 0; i < s.literals.size(); ++i) {
          std::snprintf(buf, sizeof buf, "%s%.17g", i ? ", " : "", s.literals[i]);
          out += buf;
        }
        out += "]  @" + loc(s.loc) + "\n";
        break;
      }
      case StmtKind::If:
        out += pad(d) + "if  @" + loc(s.loc) + "\n";
        expr(s.cond, d + 2);
        out += pad(d) + "then\n";
        for (StmtId c : s.thenBody) stmt(c, d + 1);
        if (s.hasElse) {
          out += pad(d) + "else\n";
          for (StmtId c : s.elseBody) stmt(c, d + 1);
        }
        out += pad(d) + "endif\n";
        break;
      case StmtKind::While:
        out += pad(d) + "while  @" + loc(s.loc) + "\n";
        expr(s.cond, d + 2);
        out += pad(d) + "loop\n";
        for (StmtId c : s.thenBody) stmt(c, d + 1);
        out += pad(d) + "endloop\n";
        break;
    }
  }

  void expr(ExprId id, int d) {
    if (id == kNoNode) {
      out += pad(d) + "<none>\n";
      return;
    }
    if (d > 400) {
      out += pad(400) + "...\n";  // deeper levels elided (keeps the dump non-recursive enough)
      return;
    }
    const Expr& e = m_.exprs[id];
    char buf[48];
    switch (e.kind) {
      case ExprKind::Number:
        std::snprintf(buf, sizeof buf, "%.17g", e.value);
        out += pad(d) + buf + "\n";
        return;
      case ExprKind::Scalar: out += pad(d) + e.name + "\n"; return;
      case ExprKind::Element:
        out += pad(d) + arr(e.array) + "[]\n";
        expr(e.a, d + 1);
        return;
      case ExprKind::Unary:
        out += pad(d) + "unary " + e.op + "\n";
        expr(e.a, d + 1);
        return;
      case ExprKind::Binary:
      case ExprKind::Compare:
      case ExprKind::Logic: {
        std::string op(1, e.op);
        if (e.kind == ExprKind::Compare)
          op = e.op == 'l' ? "<=" : e.op == 'g' ? ">=" : e.op == 'n' ? "/=" : op;
        if (e.kind == ExprKind::Logic) op = e.op == '&' ? "and" : "or";
        out += pad(d) + op + "\n";
        expr(e.a, d + 1);
        expr(e.b, d + 1);
        return;
      }
      case ExprKind::Not:
        out += pad(d) + "not\n";
        expr(e.a, d + 1);
        return;
      case ExprKind::LibCall:
      case ExprKind::ObjCall:
        out += pad(d) + (e.kind == ExprKind::LibCall ? "call " : "object ") + e.name + "\n";
        for (const CallArg& a : e.args) {
          if (a.isArray)
            out += pad(d + 1) + "array " + arr(a.array) + "\n";
          else
            expr(a.expr, d + 1);
        }
        return;
      case ExprKind::Error: out += pad(d) + "<error>\n"; return;
    }
  }

  const Module& m_;
  const ObjectDecl* obj_ = nullptr;
};

}  // namespace

std::string dumpAst(const Module& m) {
  Dumper d(m);
  for (const ObjectDecl& o : m.objects) d.object(o);
  return d.out;
}

}  // namespace hfc
