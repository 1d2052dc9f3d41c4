// Line-tracked GLSL text for the emitter: every emitted line remembers the .hf line it came
// from, which becomes GlslModel::lineMap; and the float literal spelling.
#pragma once

#include <string>
#include <vector>

namespace hfc::glsl {

class Writer {
 public:
  // One line at the current indent, mapped to the current source line.
  void line(const std::string& text);
  // Several lines (the prelude), unmapped, not indented.
  void block(const std::string& text);
  void setSourceLine(int hfLine) { hfLine_ = hfLine; }
  void indent() { ++depth_; }
  void dedent() { --depth_; }

  const std::string& code() const { return code_; }
  const std::vector<int>& lineMap() const { return lineMap_; }

 private:
  std::string code_;
  std::vector<int> lineMap_;
  int hfLine_ = 0;
  int depth_ = 0;
};

// A GLSL float literal that parses to the float nearest to v ("%.9g" with a decimal point);
// negative values are parenthesised; infinities and NaN are spelled through uintBitsToFloat.
std::string floatLiteral(double v);

// prefix + decimal n ("v12", "m3"): built by appending, which also keeps GCC 12's -Wrestrict
// false positive on `"m" + std::to_string(n)` away.
inline std::string named(const char* prefix, int n) {
  std::string s(prefix);
  s += std::to_string(n);
  return s;
}

}  // namespace hfc::glsl
