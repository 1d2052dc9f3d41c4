// The callable function table: HyperFun's built-ins (sqrt, sin, max, ...) and every hfLib
// function (hfSphere, hfBlendUni, hfShift3D, hfA_SetColor, ...), each written once as an IR
// builder expanded at lowering. The lexer reserves every name in this table.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hfc/ir/arg_kind.h"
#include "hfc/ir/ir.h"

namespace hfc {

// One actual argument at a call site: a real expression's value, or an array passed by
// reference as a run of variable slots (x, a, s or a local array).
struct LibArg {
  ArgKind kind = ArgKind::Real;
  ValueId value = kNoValue;  // Real
  int firstSlot = -1;        // Array: first slot
  int size = 0;              // Array: number of elements
  std::string name;          // Array: its HyperFun name (for messages)
};

// What a builder may report back to the lowering (deviation warnings, etc.).
struct LibContext {
  std::vector<std::string> warnings;  // announced deviations from the original (hfc/lib/README.md)
  std::vector<std::string> errors;    // compile-time errors (e.g. an array too short for the call)
};

using LibBuildFn = ValueId (*)(Builder& b, std::span<const LibArg> args, LibContext& ctx);

struct LibFunction {
  const char* name;             // lower case, as the lexer stores names
  std::vector<ArgKind> params;  // exact arity and kinds
  LibBuildFn build;
};

// nullptr when the (lower-cased) name is not callable.
const LibFunction* findLibFunction(std::string_view lowerName);
// Every entry, for the lexer's reserved-name check and for coverage tests.
std::span<const LibFunction> libFunctions();

}  // namespace hfc
