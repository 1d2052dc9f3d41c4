// Line-tracked GLSL text and float literals.
#include "hfc/glsl/glsl_writer.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace hfc::glsl {

void Writer::line(const std::string& text) {
  code_.append(2 * static_cast<size_t>(depth_ > 0 ? depth_ : 0), ' ');
  code_ += text;
  code_ += '\n';
  lineMap_.push_back(hfLine_);
}

void Writer::block(const std::string& text) {
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    code_.append(text, start, end - start);
    code_ += '\n';
    lineMap_.push_back(0);
    start = end + 1;
  }
}

std::string floatLiteral(double v) {
  if (std::isnan(v)) return "uintBitsToFloat(0x7fc00000u)";
  float f = static_cast<float>(v);  // rounds to nearest; beyond the float range: inf
  if (std::isinf(f)) return f > 0 ? "uintBitsToFloat(0x7f800000u)" : "uintBitsToFloat(0xff800000u)";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(std::fabs(f)));
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  if (std::signbit(f) && f != 0.0f) return "(-" + s + ")";
  return s;
}

}  // namespace hfc::glsl
