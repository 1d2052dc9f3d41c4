// Shared by the libFuzzer targets: compiling fuzz input as a model, the evaluation points,
// and comparing two values the way the differential targets need (NaN equals NaN).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hfc/compile.h"

namespace frep::fuzz {

// The input as HyperFun source, compiled with a small loop cap (fast executions); nothing
// when it does not compile (the diagnostics are formatted, which must not crash either).
inline std::optional<hfc::Program> compileInput(const uint8_t* data, size_t size, bool optimize) {
  std::string text(reinterpret_cast<const char*>(data), size);
  hfc::CompileOptions opts;
  opts.loopCap = 100;
  opts.optimize = optimize;
  hfc::CompiledModel m = hfc::compileSource(text, "fuzz.hf", opts);
  for (const hfc::Diagnostic& d : m.diagnostics) (void)hfc::formatDiagnostic(d);
  if (!m.ok) return std::nullopt;
  if (!hfc::verifyProgram(m.program).empty()) __builtin_trap();
  return std::move(m.program);
}

// A few points of the usual model space (inside, on and outside a unit-ish shape), 4-D.
inline const std::vector<std::vector<double>>& samplePoints() {
  static const std::vector<std::vector<double>> pts = {
      {0, 0, 0, 0}, {0.3, -0.2, 0.1, 0.5}, {1, 1, 1, 1}, {-2.5, 0.7, 3.1, -1}, {10, -10, 5, 2}};
  return pts;
}

inline std::vector<double> params(const hfc::Program& p) {
  return std::vector<double>(static_cast<size_t>(std::max(p.aDim, 1)), 0.5);
}

// Equal as the evaluators promise: both NaN, or within a relative 1e-9 (the passes fold
// in the same double arithmetic, but may reorder a commutative pair).
inline bool sameValue(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  if (a == b) return true;
  return std::fabs(a - b) <= 1e-9 * std::max(std::fabs(a), std::fabs(b));
}

}  // namespace frep::fuzz
