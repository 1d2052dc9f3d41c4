// A tiny headless GL 4.5 harness for the GLSL tests: an EGL surfaceless context (Mesa; the
// EGL device platform when no surfaceless display exists), shader compilation with the info
// log, and a fragment pass that evaluates the emitted hf_* functions at given points.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "hfc/glsl/glsl_emitter.h"

namespace glsltest {

class GlHarness {
 public:
  GlHarness();
  ~GlHarness();
  bool ok() const { return ok_; }
  const std::string& error() const { return error_; }
  std::string renderer() const;

  // Compiles a fragment shader; returns the shader id (0 on failure, log in *log).
  unsigned compileFragment(const std::string& source, std::string* log);

  struct PointOut {
    float value = 0;
    std::array<float, 3> attrs{};
    std::array<float, 4> gradient{};  // d/dx, d/dy, d/dz, value
    float lo = 0, hi = 0;             // hf_interval over [p - h, p + h]
    bool capHit = false;
    float lo0 = 0, hi0 = 0;  // hf_interval(p, p): bounds the float rounding at p
  };
  // Evaluates every form at the points (at most 64); false with *log on compile/link failure.
  bool evaluate(const hfc::GlslModel& m, const std::vector<std::array<float, 3>>& pts,
                const std::vector<float>& params, float h, std::vector<PointOut>* out,
                std::string* log);

  static constexpr int kMaxPoints = 64;

 private:
  bool ok_ = false;
  std::string error_;
  void* display_ = nullptr;
  void* context_ = nullptr;
};

// The fragment shader source evaluate() uses, with the model code after #version.
std::string evalShaderSource(const hfc::GlslModel& m);
// Line (1-based) of the full shader at which the model code starts.
int evalShaderFirstLine();

}  // namespace glsltest
