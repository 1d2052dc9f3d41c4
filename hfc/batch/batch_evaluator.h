// The batch evaluator: the IR evaluated in float over many points at once (structure of
// arrays, SIMD, masked control flow). What the Embree callbacks and the CPU renderer call.
#pragma once

#include <bit>
#include <cstdint>
#include <memory>
#include <span>

#include "hfc/ir/ir.h"

namespace hfc {

// What a point whose evaluation stopped at a loop cap gets for its value and gradient: a NaN
// (no value: outside, as the point evaluator's LoopCap status) with its own payload, so a ray
// search can tell it from a domain error's NaN (docs/ray_methods.md, "Loop caps").
inline constexpr uint32_t kLoopCapNaNBits = 0x7fc0ca90u;
inline float loopCapNaN() { return std::bit_cast<float>(kLoopCapNaNBits); }
inline bool isLoopCapNaN(float v) { return std::bit_cast<uint32_t>(v) == kLoopCapNaNBits; }

// Batch: n points given as separate coordinate arrays (structure of arrays).
class BatchEvaluator {
 public:
  explicit BatchEvaluator(const Program& p);
  ~BatchEvaluator();
  void setParams(std::span<const float> params);
  // out[i] = f(xs[i], ys[i], zs[i]); any n. Thread-safe if each thread has its own evaluator.
  void eval(const float* xs, const float* ys, const float* zs, float* out, int n);
  // Same, also writing the attributes: attrs[k][i] = s[k+1] at point i (k < sDim).
  void evalWithAttrs(const float* xs, const float* ys, const float* zs, float* out,
                     float* const* attrs, int n);
  // Value and gradient: gx/gy/gz = df/dx etc.
  void evalGrad(const float* xs, const float* ys, const float* zs, float* out, float* gx, float* gy,
                float* gz, int n);
  bool loopCapHit() const;  // since the last reset
  void resetLoopCap();
  // Arithmetic instructions of the tapes eval and evalGrad run (built here if not yet): what
  // one evaluation costs, for the renderer's operation counts.
  int valueInstructions();
  int gradientInstructions();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hfc
