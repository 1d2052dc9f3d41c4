// The kind of a callable function's parameter, and of the argument passed for it: a real
// value, or an array passed by reference. One type from the function table (hfc/lib) through
// the parser's signature lookup (hfc/front) to the lowering.
#pragma once

#include <cstdint>

namespace hfc {

enum class ArgKind : uint8_t { Real, Array };

}  // namespace hfc
