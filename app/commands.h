// The frep sub-commands (docs/frep_command.md). Each is declared on the frep CLI11 app by its
// add* function, whose options fill the command's options struct, and run by its run*
// function, which returns the exit code: 0 success; 1 failure (a render error, or a
// comparison over its thresholds); 2 an unreadable or incomparable input of compare/validate.
// Usage mistakes are UsageError (options.h), failures AppError (app_error.h).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "app/app_error.h"
#include "app/backend.h"
#include "app/compare_options.h"
#include "app/render_job.h"
#include "gpu/context.h"

namespace frep {

struct RenderOptions {
  JobOptions job;
  BackendChoice backend;
  std::string outPath;  // "" for MODEL.png, or nothing written with --frames
  int frames = 0;       // 0: one frame and no timing line
  PixelWindow crop;     // empty: the whole image
  bool stats = false;   // --stats: the evaluator-work line of the last frame
};
CLI::App* addRenderCommand(CLI::App& app, RenderOptions& o);
int runRender(const RenderOptions& o);

struct CompareCommandOptions {
  std::string pathA, pathB;
  CompareOptions compare;
};
CLI::App* addCompareCommand(CLI::App& app, CompareCommandOptions& o);
int runCompare(const CompareCommandOptions& o);

struct ValidateOptions {
  JobOptions job;
  gpu::ContextKind context = gpu::ContextKind::Auto;
  bool reference = false;  // the CPU side in its reference mode
  std::string savePrefix;  // "" for no EXR files
  CompareOptions compare;
};
CLI::App* addValidateCommand(CLI::App& app, ValidateOptions& o);
int runValidate(const ValidateOptions& o);

}  // namespace frep
