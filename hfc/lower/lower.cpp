// Lowering AST -> IR, statement by statement and expression by expression, in source order
// (the order the original's stack machine evaluates them).
#include "hfc/lower/lower.h"

#include <set>
#include <stdexcept>

#include "hfc/front/parser.h"
#include "hfc/lib/library.h"

namespace hfc {

namespace {

struct LowerAbort {};

// One instance of an object: the main one, or an inlined call.
struct Frame {
  const ObjectDecl* obj = nullptr;
  int xFirst = -1;
  int aFirst = -1;  // -1: a[] are Param ops
  int sFirst = -1;
  std::vector<int> arrayFirst;
  std::vector<int> scalarSlot;
};

class Lowerer {
 public:
  Lowerer(const Module& m, Program& p, DiagSink& d, const LowerOptions& o)
      : m_(m), p_(p), b_(p), diags_(d), opts_(o) {}

  bool run(int index) {
    const ObjectDecl& obj = m_.objects[index];
    p_.objectName = obj.name;
    p_.xDim = obj.xDim;
    p_.aDim = obj.aDim;
    p_.sDim = obj.sDim;
    p_.loopCap = opts_.loopCap;
    try {
      Frame f;
      f.obj = &obj;
      b_.setLoc(obj.loc);
      f.xFirst = b_.newArray("x", obj.xDim, SlotRole::X);
      for (int i = 0; i < obj.xDim; ++i) b_.store(f.xFirst + i, b_.input(i));
      f.sFirst = b_.newArray("s", obj.sDim, SlotRole::S);
      for (int i = 0; i < obj.sDim; ++i) b_.store(f.sFirst + i, b_.constant(0.0));
      if (obj.aNeedsSlots) {
        f.aFirst = b_.newArray("a", obj.aDim, SlotRole::Local);
        for (int i = 0; i < obj.aDim; ++i) b_.store(f.aFirst + i, b_.param(i));
      }
      declareLocals(f, "");
      body(f);
      b_.setLoc(obj.resultLoc);
      p_.result = expr(f, obj.result);
      for (int i = 0; i < obj.sDim; ++i) p_.attrSlots.push_back(f.sFirst + i);
    } catch (LowerAbort&) {
      return false;
    }
    return !diags_.hasErrors();
  }

 private:
  void checkBudget(SourceLoc loc) {
    if (p_.code.size() + p_.slots.size() > opts_.maxInstructions) {
      diags_.error(loc, "model too large: more than " + std::to_string(opts_.maxInstructions) +
                            " IR instructions after inlining object calls");
      throw LowerAbort{};
    }
  }

  void declareLocals(Frame& f, const std::string& prefix) {
    const ObjectDecl& o = *f.obj;
    for (const ArrayDecl& d : o.arrays)
      f.arrayFirst.push_back(b_.newArray(prefix + d.name, d.size));
    for (const std::string& s : o.scalars) f.scalarSlot.push_back(b_.newSlot(prefix + s));
    checkBudget(o.loc);
  }

  void body(const Frame& f) {
    for (StmtId s : f.obj->body) stmt(f, s);
  }

  // ---- arrays
  int arraySize(const Frame& f, const ArrayRef& r) const {
    switch (r.kind) {
      case ArrayRef::Kind::X: return f.obj->xDim;
      case ArrayRef::Kind::A: return f.obj->aDim;
      case ArrayRef::Kind::S: return f.obj->sDim;
      case ArrayRef::Kind::Local: return f.obj->arrays[r.local].size;
    }
    return 0;
  }
  int firstSlot(const Frame& f, const ArrayRef& r) const {
    switch (r.kind) {
      case ArrayRef::Kind::X: return f.xFirst;
      case ArrayRef::Kind::A: return f.aFirst;
      case ArrayRef::Kind::S: return f.sFirst;
      case ArrayRef::Kind::Local: return f.arrayFirst[r.local];
    }
    return -1;
  }
  std::string arrayName(const Frame& f, const ArrayRef& r) const {
    switch (r.kind) {
      case ArrayRef::Kind::X: return "x";
      case ArrayRef::Kind::A: return "a";
      case ArrayRef::Kind::S: return "s";
      case ArrayRef::Kind::Local: return f.obj->arrays[r.local].name;
    }
    return "?";
  }
  // Element i (0-based, in range) of an array as a value.
  ValueId readElem(const Frame& f, const ArrayRef& r, int i) {
    int first = firstSlot(f, r);
    if (first < 0) return b_.param(i);
    return b_.load(first + i);
  }
  // A constant index expression: its rounded value, else 0.
  int constIndex(ExprId idx) const {
    const Expr& e = m_.exprs[idx];
    if (e.kind != ExprKind::Number) return 0;
    return hfRound(e.value);
  }
  // A constant index outside 1..size: a run-time domain error at every point (the read has
  // no value, NaN; the write does nothing), told at compile time.
  void warnConstIndex(ExprId idx, int size, bool write) {
    const Expr& e = m_.exprs[idx];
    if (e.kind != ExprKind::Number) return;
    const int k = hfRound(e.value);
    if (k >= 1 && k <= size) return;
    diags_.warning(
        e.loc, "index " + std::to_string(k) + " is outside the array (1.." + std::to_string(size) +
                   "): " + (write ? "the assignment does nothing" : "the value is NaN (no value)"));
  }

  // ---- statements
  void stmt(const Frame& f, StmtId id) {
    const Stmt& s = m_.stmts[id];
    checkBudget(s.loc);
    switch (s.kind) {
      case StmtKind::Assign: {
        ValueId v = expr(f, s.value);
        b_.setLoc(s.loc);
        b_.store(f.scalarSlot[s.var], v);
        return;
      }
      case StmtKind::AssignElem: {
        int size = arraySize(f, s.array), first = firstSlot(f, s.array);
        int k = constIndex(s.index);
        ValueId idx = kNoValue;
        warnConstIndex(s.index, size, true);
        if (k < 1 || k > size) idx = expr(f, s.index);
        ValueId v = expr(f, s.value);
        b_.setLoc(s.loc);
        if (idx == kNoValue)
          b_.store(first + k - 1, v);
        else
          b_.storeIndexed(first, size, idx, v);
        return;
      }
      case StmtKind::AssignAll: {
        int first = firstSlot(f, s.array);
        b_.setLoc(s.loc);
        for (size_t i = 0; i < s.literals.size(); ++i)
          b_.store(first + static_cast<int>(i), b_.constant(s.literals[i]));
        return;
      }
      case StmtKind::If: {
        ValueId c = expr(f, s.cond);
        b_.setLoc(s.loc);
        b_.beginIf(c);
        for (StmtId t : s.thenBody) stmt(f, t);
        if (s.hasElse) {
          b_.setLoc(s.loc);
          b_.beginElse();
          for (StmtId t : s.elseBody) stmt(f, t);
        }
        b_.setLoc(s.loc);
        b_.endIf();
        return;
      }
      case StmtKind::While: {
        b_.setLoc(s.loc);
        b_.beginLoop(opts_.loopCap);
        ValueId c = expr(f, s.cond);
        b_.setLoc(s.loc);
        b_.loopTest(c);
        for (StmtId t : s.thenBody) stmt(f, t);
        b_.setLoc(s.loc);
        b_.endLoop();
        return;
      }
    }
  }

  // ---- expressions
  ValueId expr(const Frame& f, ExprId id) {
    const Expr& e = m_.exprs[id];
    switch (e.kind) {
      case ExprKind::Number: b_.setLoc(e.loc); return b_.constant(e.value);
      case ExprKind::Scalar: b_.setLoc(e.loc); return b_.load(f.scalarSlot[e.var]);
      case ExprKind::Element: {
        int size = arraySize(f, e.array), first = firstSlot(f, e.array);
        int k = constIndex(e.a);
        if (k >= 1 && k <= size) {
          b_.setLoc(e.loc);
          return readElem(f, e.array, k - 1);
        }
        warnConstIndex(e.a, size, false);
        ValueId idx = expr(f, e.a);
        b_.setLoc(e.loc);
        if (first < 0) {  // cannot happen: the parser gives such an a[] slots
          diags_.error(e.loc, "internal: dynamic index into a[] without slots");
          throw LowerAbort{};
        }
        return b_.loadIndexed(first, size, idx);
      }
      case ExprKind::Unary: {
        ValueId a = expr(f, e.a);
        if (e.op == '+') return a;
        b_.setLoc(e.loc);
        return b_.neg(a);  // '-' and '~' (negation of a function is -f)
      }
      case ExprKind::Binary:
      case ExprKind::Compare:
      case ExprKind::Logic: return chain(f, id);
      case ExprKind::Not: {
        ValueId a = expr(f, e.a);
        b_.setLoc(e.loc);
        return b_.unary(Op::Not, a);
      }
      case ExprKind::LibCall: return libCall(f, e);
      case ExprKind::ObjCall: return objCall(f, e);
      case ExprKind::Error: break;
    }
    diags_.error(e.loc, "internal: cannot lower an erroneous expression");
    throw LowerAbort{};
  }

  static bool isChainNode(const Expr& e) {
    return e.kind == ExprKind::Binary || e.kind == ExprKind::Compare || e.kind == ExprKind::Logic;
  }
  static Op chainOp(const Expr& e) {
    if (e.kind == ExprKind::Binary) return binaryOp(e.op);
    if (e.kind == ExprKind::Logic) return e.op == '&' ? Op::And : Op::Or;
    switch (e.op) {
      case '<': return Op::Lt;
      case 'l': return Op::Le;
      case '>': return Op::Gt;
      case 'g': return Op::Ge;
      case '=': return Op::EqEps;
      case 'n': return Op::NeEps;
      default: throw std::logic_error(std::string("lowering: unknown comparison '") + e.op + "'");
    }
  }

  // A left-deep chain of binary operators, lowered along its left spine without recursion
  // (left operand first, as the original evaluates).
  ValueId chain(const Frame& f, ExprId id) {
    std::vector<ExprId> spine;
    ExprId n = id;
    while (isChainNode(m_.exprs[n])) {
      spine.push_back(n);
      n = m_.exprs[n].a;
    }
    ValueId acc = expr(f, n);
    for (size_t i = spine.size(); i-- > 0;) {
      const Expr& e = m_.exprs[spine[i]];
      ValueId r = expr(f, e.b);
      b_.setLoc(e.loc);
      acc = b_.binary(chainOp(e), acc, r);
    }
    return acc;
  }

  static Op binaryOp(char op) {
    switch (op) {
      case '+': return Op::Add;
      case '-': return Op::Sub;
      case '*': return Op::Mul;
      case '/': return Op::Div;
      case '^': return Op::Pow;
      case '|': return Op::ROr;
      case '&':
      case '@': return Op::RAnd;
      case '\\': return Op::RSub;
      default: throw std::logic_error(std::string("lowering: unknown operator '") + op + "'");
    }
  }

  ValueId libCall(const Frame& f, const Expr& e) {
    const LibFunction* fn = findLibFunction(e.name);
    if (!fn) {
      diags_.error(e.loc, "unknown function '" + e.name + "'");
      throw LowerAbort{};
    }
    std::vector<LibArg> args;
    for (const CallArg& a : e.args) {
      LibArg la;
      if (a.isArray) {
        la.kind = ArgKind::Array;
        la.firstSlot = firstSlot(f, a.array);
        la.size = arraySize(f, a.array);
        la.name = arrayName(f, a.array);
        if (la.firstSlot < 0) {
          diags_.error(a.array.loc, "internal: array argument without slots");
          throw LowerAbort{};
        }
      } else {
        la.kind = ArgKind::Real;
        la.value = expr(f, a.expr);
      }
      args.push_back(std::move(la));
    }
    b_.setLoc(e.loc);
    LibContext ctx;
    ValueId v = fn->build(b_, args, ctx);
    for (const std::string& w : ctx.warnings)
      if (warned_.insert(e.name + "\n" + w).second) diags_.warning(e.loc, w);
    for (const std::string& err : ctx.errors) diags_.error(e.loc, err);
    if (!ctx.errors.empty() || v == kNoValue) {
      if (ctx.errors.empty())
        diags_.error(e.loc, "internal: library function '" + e.name + "' produced no value");
      throw LowerAbort{};
    }
    checkBudget(e.loc);
    return v;
  }

  // Inlines an earlier object: arguments copied into fresh slots, s copied back.
  ValueId objCall(const Frame& f, const Expr& e) {
    const ObjectDecl& c = m_.objects[e.object];
    if (++depth_ > opts_.maxCallDepth) {
      diags_.error(e.loc, "object calls nested too deeply");
      throw LowerAbort{};
    }
    b_.setLoc(e.loc);
    std::string prefix = c.name + "#" + std::to_string(++calls_) + ".";
    Frame g;
    g.obj = &c;
    const ArrayRef& xa = e.args[0].array;
    const ArrayRef& aa = e.args[1].array;
    ArrayRef sa;
    sa.kind = ArrayRef::Kind::S;
    if (e.args.size() > 2) sa = e.args[2].array;
    g.xFirst = b_.newArray(prefix + "x", c.xDim);
    for (int i = 0; i < c.xDim; ++i) b_.store(g.xFirst + i, readElem(f, xa, i));
    g.aFirst = b_.newArray(prefix + "a", c.aDim);
    for (int i = 0; i < c.aDim; ++i) b_.store(g.aFirst + i, readElem(f, aa, i));
    int sCopy = std::min(c.sDim, arraySize(f, sa));
    g.sFirst = b_.newArray(prefix + "s", c.sDim);
    for (int i = 0; i < c.sDim; ++i)
      b_.store(g.sFirst + i, i < sCopy ? readElem(f, sa, i) : b_.constant(0.0));
    declareLocals(g, prefix);
    body(g);
    b_.setLoc(c.resultLoc);
    ValueId v = expr(g, c.result);
    b_.setLoc(e.loc);
    int sFirst = firstSlot(f, sa);
    for (int i = 0; i < sCopy; ++i) b_.store(sFirst + i, b_.load(g.sFirst + i));
    --depth_;
    return v;
  }

  const Module& m_;
  Program& p_;
  Builder b_;
  DiagSink& diags_;
  LowerOptions opts_;
  int depth_ = 0;
  int calls_ = 0;
  std::set<std::string> warned_;
};

}  // namespace

bool lowerObject(const Module& m, int objectIndex, Program& out, DiagSink& diags,
                 const LowerOptions& opts) {
  if (objectIndex < 0 || objectIndex >= static_cast<int>(m.objects.size())) return false;
  Lowerer l(m, out, diags, opts);
  return l.run(objectIndex);
}

}  // namespace hfc
