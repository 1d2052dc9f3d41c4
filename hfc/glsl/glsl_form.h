// The emitter's inner interface: one walker over the IR's structured regions, and one Form
// per kind of generated function (value/attributes in float, gradient in vec4 duals,
// interval in vec2, the value and the gradient again in double). A form spells the constants,
// inputs and pure ops in its own type and may override how indexed memory and control flow are
// written (the interval form does).
#pragma once

#include <string>
#include <vector>

#include "hfc/glsl/glsl_writer.h"
#include "hfc/ir/ir.h"

namespace hfc::glsl {

// Where each slot lives: a scalar local "rK" or an element "mG[i]" of a local array (the
// slots reached by LoadIdx/StoreIdx, overlapping ranges merged into one array).
struct SlotLayout {
  explicit SlotLayout(const Program& p);
  std::string ref(int slot) const;
  std::vector<int> group;   // per slot: array group, -1 = scalar
  std::vector<int> offset;  // per slot: index inside its group
  std::vector<int> groupFirst, groupSize;
  std::vector<int> xIndex;  // per slot: 0-based coordinate for SlotRole::X, else -1
};

struct Walk;

class Form {
 public:
  virtual ~Form() = default;
  virtual const char* type() const = 0;  // "float", "vec4", "vec2"
  virtual std::string zero() const = 0;
  virtual std::string constant(double v) const = 0;
  virtual std::string input(int index0) const = 0;
  virtual std::string param(int index0, int aDim) const = 0;
  // The expression of a pure op (not Const/Input/Param) over operand expressions.
  virtual std::string pure(Op op, const std::string& a, const std::string& b,
                           const std::string& c) const = 0;

  // Defaults: the point semantics of memory and control flow, via scalarOf().
  virtual std::string scalarOf(const std::string& v) const { return v; }
  virtual void loadIdx(Walk& w, int id) const;
  virtual void storeIdx(Walk& w, int id) const;
  virtual void beginIf(Walk& w, int id) const;
  virtual void elseBranch(Walk& w, int ifId) const;
  virtual void endIf(Walk& w, int ifId, bool hadElse) const;
  virtual void beginLoop(Walk& w, int id) const;
  virtual void loopTest(Walk& w, int loopId, int id) const;
  virtual void endLoop(Walk& w, int loopId) const;
};

// The state of one function body's emission.
struct Walk {
  const Program& p;
  Writer& out;
  const SlotLayout& layout;
  const Form& form;
  int loopCap;                            // 0: each Loop's own cap
  std::vector<std::vector<int>> written;  // per If/Loop instruction: slots stored inside

  std::string val(ValueId v) const { return named("v", v); }
  std::string slot(int s) const { return layout.ref(s); }
  int capOf(int loopId) const;
};

// Declares and initialises every slot (x copies from the inputs, the rest zero) and emits
// the instructions; the caller writes the function head and the return.
void walkBody(const Program& p, const Form& form, const SlotLayout& layout, int loopCap,
              Writer& out);

// A GLSL call of f on one or two argument expressions: "f(a)", "f(a, b)".
inline std::string call(const char* f, const std::string& a) {
  return std::string(f) + "(" + a + ")";
}
inline std::string call(const char* f, const std::string& a, const std::string& b) {
  return std::string(f) + "(" + a + ", " + b + ")";
}

// The forms: the value form in float and double (glsl_value_form.cpp), the gradient form in
// float and double duals (glsl_gradient_form.cpp), the interval form.
const Form& valueForm();
const Form& doubleForm();
const Form& gradientForm();
const Form& doubleGradientForm();
const Form& intervalForm();

}  // namespace hfc::glsl
