// The failure every frep sub-command reports the same way: what() is the complete message,
// printed as "frep: error: ..." with exit code 1.
#pragma once

#include <stdexcept>

namespace frep {

struct AppError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace frep
