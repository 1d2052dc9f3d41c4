// The two precisions the value and gradient forms are emitted in: float for the search and
// the shading, double for the re-evaluation of samples whose float value is not finite
// (docs/ray_methods.md, "Float overflow"). A precision spells the types, literals and the
// names of the functions GLSL has no double overload for.
#pragma once

#include <string>

namespace hfc::glsl {

struct Precision {
  const char* scalar;  // "float" / "double"
  const char* dual;    // "vec4" / "dvec4"
  const char* zero;    // the literal 0
  const char* one;     // the literal 1
  const char* eps;     // HyperFun's EPS
  std::string (*literal)(double);
  bool isDouble;
  // The parameter a[i+1] of the float uniform hf_a in this precision.
  std::string param(int i) const;
  // A transcendental function: GLSL's own in float, the prelude's hf_ helper in double
  // (prelude/double.glsl), which GLSL lacks.
  std::string transcendental(const char* glslName) const;
};

const Precision& floatPrecision();
const Precision& doublePrecision();

// A GLSL double literal ("%.17g" with a decimal point and the LF suffix) that parses to v;
// negative values parenthesised, infinities and NaN spelled through float.
std::string doubleLiteral(double v);

}  // namespace hfc::glsl
