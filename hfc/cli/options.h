// The hfc command line, parsed by CLI11: `hfc MODEL.hf [options]` or `hfc conform DIR`.
// Exit codes: help and --version 0, a usage mistake kUsageExit.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hfc/compile.h"

namespace hfc {

constexpr int kUsageExit = 64;

enum class Dump { None, Tokens, Ast, Ir, Glsl };

struct CommandLine {
  std::string conformDir;  // set: `hfc conform DIR`, the rest unused
  std::string model;
  Dump dump = Dump::None;
  std::vector<double> params;                // --param: a[1], a[2], ...
  std::optional<std::vector<double>> point;  // --eval: 1 to 4 coordinates
  CompileOptions compile;
};

// Parses argv into `out`. Returns the exit code when hfc must stop at once (help or version
// printed: 0; a usage mistake printed: kUsageExit), nothing when it goes on.
std::optional<int> parseCommandLine(int argc, char** argv, CommandLine& out);

}  // namespace hfc
