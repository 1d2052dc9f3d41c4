// The float and double precisions of glsl_precision.h, and the double literal's spelling.
#include "hfc/glsl/glsl_precision.h"

#include <cmath>
#include <cstdio>

#include "hfc/glsl/glsl_writer.h"

namespace hfc::glsl {

std::string doubleLiteral(double v) {
  if (std::isnan(v)) return "hf_nan_d()";
  if (std::isinf(v))
    return v > 0 ? "double(uintBitsToFloat(0x7f800000u))" : "double(uintBitsToFloat(0xff800000u))";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.17g", std::fabs(v));
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  s += "LF";
  if (std::signbit(v) && v != 0.0) return "(-" + s + ")";
  return s;
}

std::string Precision::param(int i) const {
  const std::string a = "hf_a[" + std::to_string(i) + "]";
  return isDouble ? "double(" + a + ")" : a;
}

std::string Precision::transcendental(const char* glslName) const {
  return isDouble ? std::string("hf_") + glslName : std::string(glslName);
}

const Precision& floatPrecision() {
  static const Precision p{"float", "vec4", "0.0", "1.0", "HF_EPS", floatLiteral, false};
  return p;
}

const Precision& doublePrecision() {
  static const Precision p{"double", "dvec4", "0.0LF", "1.0LF", "1e-6LF", doubleLiteral, true};
  return p;
}

}  // namespace hfc::glsl
