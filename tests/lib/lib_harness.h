// Test harness for the hfLib builders: builds a Program around one library call (x copied
// into X slots as the lowering does, local arrays filled from constants, s as S slots),
// evaluates it with the strict PointEvaluator, and gives random inputs.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "hfc/eval/evaluators.h"
#include "hfc/ir/ir.h"
#include "hfc/lib/library.h"

namespace hfc::test {

struct LibCall {
  Program p;
  Builder b{p};
  LibContext ctx;
  std::vector<LibArg> args;
  int xs = -1, ss = -1;
  std::vector<int> arrays;  // first slot of each array argument, in order

  explicit LibCall(int xSize = 3, int sSize = 0) {
    p.xDim = xSize;
    xs = b.newArray("x", xSize, SlotRole::X);
    for (int i = 0; i < xSize; ++i) b.store(xs + i, b.input(i));
    if (sSize > 0) {
      p.sDim = sSize;
      ss = b.newArray("s", sSize, SlotRole::S);
      for (int i = 0; i < sSize; ++i) p.attrSlots.push_back(ss + i);
    }
  }
  LibCall& x() { return arrayAt(xs, p.xDim, "x"); }
  LibCall& s() { return arrayAt(ss, p.sDim, "s"); }
  LibCall& arrayAt(int first, int size, const std::string& name) {
    LibArg a;
    a.kind = ArgKind::Array;
    a.firstSlot = first;
    a.size = size;
    a.name = name;
    args.push_back(a);
    arrays.push_back(first);
    return *this;
  }
  LibCall& array(const std::vector<double>& v, const std::string& name = "arr") {
    int first = b.newArray(name, static_cast<int>(v.size()));
    for (size_t i = 0; i < v.size(); ++i) b.store(first + static_cast<int>(i), b.constant(v[i]));
    return arrayAt(first, static_cast<int>(v.size()), name);
  }
  LibCall& real(double v) {
    LibArg a;
    a.value = b.constant(v);
    args.push_back(a);
    return *this;
  }
  // Expands the call; the program's result is the call's value (or `load(slot)` after it).
  Program& build(const std::string& name) {
    const LibFunction* f = findLibFunction(name);
    EXPECT_NE(f, nullptr) << name;
    if (!f) return p;
    EXPECT_EQ(f->params.size(), args.size()) << name;
    p.result = f->build(b, args, ctx);
    EXPECT_EQ(verifyProgram(p), "") << name;
    return p;
  }
  // Appends a load of slot as the program result (to read a mutated array element).
  void resultSlot(int slot) { p.result = b.load(slot); }
};

inline PointResult evalAt(const Program& p, std::vector<double> x) {
  PointEvaluator ev(p);
  std::vector<double> a(1, 0.0);
  return ev.eval(x, a);
}

inline double valueAt(const Program& p, std::vector<double> x) {
  PointResult r = evalAt(p, x);
  EXPECT_EQ(r.status, EvalStatus::Ok) << r.error;
  return r.value;
}

// The value at p of library function `name` called on x, then the given arrays, then the given
// reals; ctx, when given, receives the call's context (its warnings and errors).
inline double callLib(const std::string& name, const std::vector<std::vector<double>>& arrays,
                      const std::vector<double>& reals, const std::vector<double>& p,
                      LibContext* ctx = nullptr) {
  LibCall k;
  k.x();
  for (const std::vector<double>& a : arrays) k.array(a);
  for (double r : reals) k.real(r);
  Program& prog = k.build(name);
  if (ctx) *ctx = k.ctx;
  return valueAt(prog, p);
}

// |got - want| <= tol * max(1, |want|)
inline ::testing::AssertionResult near(double got, double want, double tol = 1e-9) {
  if (std::isnan(want) && std::isnan(got)) return ::testing::AssertionSuccess();
  double err = std::fabs(got - want);
  if (err <= tol * std::max(1.0, std::fabs(want))) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got " << got << " want " << want << " err " << err;
}

struct Rng {
  std::mt19937_64 g{12345};
  double uni(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g); }
  std::vector<double> vec(int n, double lo, double hi) {
    std::vector<double> v(n);
    for (double& e : v) e = uni(lo, hi);
    return v;
  }
};

}  // namespace hfc::test
