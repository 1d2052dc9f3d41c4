// Shared helpers for the hfLib IR builders: argument access (real values, array elements as
// variable slots), the x-size sentinel check, and small formula pieces (p - c, sums of
// squares, guarded divisors) used by several function families.
#pragma once

#include <cmath>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "hfc/ir/ir.h"
#include "hfc/lib/library.h"

namespace hfc::lib {

// One call being expanded: the builder, the actual arguments and the report channel.
class Call {
 public:
  Call(const char* fn, Builder& b, std::span<const LibArg> args, LibContext& ctx)
      : fn_(fn), b_(b), args_(args), ctx_(ctx) {}

  Builder& b() { return b_; }
  LibContext& ctx() { return ctx_; }
  const char* fn() const { return fn_; }

  ValueId real(int i) const { return args_[i].value; }
  int size(int i) const { return args_[i].size; }
  // Element k (0-based) of array argument i; reading past its end is a compile error
  // (the original reads neighbouring stack cells there).
  ValueId elem(int i, int k);
  // Element at a run-time index (0-based value), range-checked by LoadIdx.
  ValueId elemAt(int i, ValueId index0);
  void setElem(int i, int k, ValueId v);
  bool hasElem(int i, int k) const { return k >= 0 && k < args_[i].size; }

  // The three coordinates of array argument i (usually x).
  void point(int i, ValueId out[3]) {
    for (int k = 0; k < 3; ++k) out[k] = elem(i, k);
  }
  // (X, Y, Z) = p - c for array arguments ip (point) and ic (centre).
  void centred(int ip, int ic, ValueId out[3]) {
    for (int k = 0; k < 3; ++k) out[k] = b_.sub(elem(ip, k), elem(ic, k));
  }
  // True when argument i (the x array) has exactly 3 elements.
  bool x3(int i = 0) const { return args_[i].size == 3; }

  ValueId c(double v) { return b_.constant(v); }
  ValueId sentinel() { return b_.constant(kSentinel); }
  ValueId nan() { return b_.constant(std::numeric_limits<double>::quiet_NaN()); }
  void error(const std::string& msg) { ctx_.errors.push_back(std::string(fn_) + ": " + msg); }
  void warning(const std::string& msg) { ctx_.warnings.push_back(std::string(fn_) + ": " + msg); }

  // Compile-time value of v when it is a constant (directly, or a load of a slot whose last
  // store in straight-line code before it was a constant); false otherwise.
  bool constValue(ValueId v, double& out) const;

 private:
  const char* fn_;
  Builder& b_;
  std::span<const LibArg> args_;
  LibContext& ctx_;
};

// Small formula helpers.
inline ValueId sum3(Builder& b, ValueId a, ValueId c, ValueId d) { return b.add(b.add(a, c), d); }
inline ValueId sumSq3(Builder& b, ValueId a, ValueId c, ValueId d) {
  return b.add(b.add(b.sq(a), b.sq(c)), b.sq(d));
}
// cond ? v : 1 : a divisor that is only used where cond holds (Select evaluates both sides,
// and Div is strict in the point evaluator).
inline ValueId guardDen(Builder& b, ValueId cond, ValueId v) {
  return b.select(cond, v, b.constant(1.0));
}
// C pow(u, e) for u >= 0 (not HyperFun '^'): exp(e*log(u)), 0 at u == 0 for e > 0.
ValueId cPowNonNeg(Builder& b, ValueId u, ValueId e);
// Truth helpers (results 1.0 / 0.0).
inline ValueId lt(Builder& b, ValueId x, ValueId y) { return b.binary(Op::Lt, x, y); }
inline ValueId le(Builder& b, ValueId x, ValueId y) { return b.binary(Op::Le, x, y); }
inline ValueId gt(Builder& b, ValueId x, ValueId y) { return b.binary(Op::Gt, x, y); }
inline ValueId ge(Builder& b, ValueId x, ValueId y) { return b.binary(Op::Ge, x, y); }
inline ValueId lor(Builder& b, ValueId x, ValueId y) { return b.binary(Op::Or, x, y); }
inline ValueId land(Builder& b, ValueId x, ValueId y) { return b.binary(Op::And, x, y); }
// HyperFun ALPHA = 0 R-functions as written in hfLib C code.
inline ValueId rInt(Builder& b, ValueId x, ValueId y) { return b.binary(Op::RAnd, x, y); }
inline ValueId rUni(Builder& b, ValueId x, ValueId y) { return b.binary(Op::ROr, x, y); }

constexpr ArgKind R = ArgKind::Real;
constexpr ArgKind A = ArgKind::Array;

// Builder for a table entry whose expansion is not available yet: a compile error naming
// the function (the name stays reserved and callable with the right arity).
ValueId notImplemented(Call& k);

// Registration of each family into the one table (library.cpp calls them in order).
using Table = std::vector<LibFunction>;
void addBuiltins(Table& t);
void addPrimitives(Table& t);
void addDistancePrimitives(Table& t);
void addOperations(Table& t);
void addSardf(Table& t);
void addSpaceMaps(Table& t);
void addSkeletal(Table& t);
void addConvolution(Table& t);
void addNoise(Table& t);
void addBezier(Table& t);
void addAttributes(Table& t);
void addColourMaps(Table& t);

}  // namespace hfc::lib

// Defines a LibBuildFn named fnName whose body sees `Call& k` and `Builder& b`.
#define HF_LIB_FN(fnName, hfName)                                               \
  static ValueId fnName##Body(::hfc::lib::Call& k, ::hfc::Builder& b);          \
  static ValueId fnName(::hfc::Builder& b, std::span<const ::hfc::LibArg> args, \
                        ::hfc::LibContext& ctx) {                               \
    ::hfc::lib::Call k(hfName, b, args, ctx);                                   \
    return fnName##Body(k, b);                                                  \
  }                                                                             \
  static ValueId fnName##Body(::hfc::lib::Call& k, ::hfc::Builder& b)

namespace hfc::lib {
// Perlin noise3 with frep's fixed tables (perlin.cpp), for reuse by other attribute maps.
ValueId perlinNoise3(Builder& b, const ValueId p[3]);
}  // namespace hfc::lib

namespace hfc::lib {
// Gardner's series product Sx*Sy*Sz (noise.cpp), amplitude a1, frequency a2.
ValueId gardner(Builder& b, ValueId p[3], ValueId a1, ValueId a2, ValueId phase);
}  // namespace hfc::lib
