// The frep sub-commands. Each returns the process exit code: 0 success; 1 failure (a render
// error, or a comparison over its thresholds); 2 a usage mistake or an unreadable input file
// for compare/validate (see docs/frep_command.md).
#pragma once

#include <stdexcept>

namespace frep {

// A failure the user must see; what() is the complete message (printed as "frep: error: ...").
struct AppError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

int runRender(int argc, char** argv);    // argv[0] = "frep", argv[1] = "render"
int runCompare(int argc, char** argv);
int runValidate(int argc, char** argv);

extern const char* const kRenderUsage;
extern const char* const kCompareUsage;
extern const char* const kValidateUsage;

}  // namespace frep
