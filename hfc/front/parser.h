// The HyperFun parser (int_parse_N.c of the original: same grammar, same precedence, same
// name resolution while parsing), with error recovery: after an error it skips to the next
// ';' and goes on, so one run reports several errors. Bounded: nesting depth, expression
// size, array sizes and error count are capped, so no input can crash or hang it.
#pragma once

#include <functional>
#include <string_view>
#include <vector>

#include "hfc/front/ast.h"
#include "hfc/front/diagnostics.h"
#include "hfc/front/token.h"
#include "hfc/ir/arg_kind.h"

namespace hfc {

// Looks up a callable function by lower-case name: returns false when there is none, else
// fills *params (when non-null) with its exact parameter kinds.
using FunctionSignatures = std::function<bool(std::string_view name, std::vector<ArgKind>* params)>;

struct ParseLimits {
  int maxNesting = 200;          // parentheses / prefix operators / nested if-while
  int maxExprDepth = 3000;       // height of one expression tree (long operator chains)
  int maxArraySize = 100000;     // elements of one array (x, a, s or local)
  int maxObjectSlots = 1000000;  // elements of all arrays of one object
};

Module parseModule(const std::vector<Token>& tokens, DiagSink& diags,
                   const FunctionSignatures& functions, const ParseLimits& limits = {});

// HyperFun's HF_round: round half up (ceil, minus one if more than .5 above).
int hfRound(double d);

}  // namespace hfc
