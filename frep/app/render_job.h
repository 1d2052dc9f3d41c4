// What `frep render` and `frep validate` share: the model compiled by hfc and the scene
// (scene file, then command-line overrides), ready for a backend.
#pragma once

#include <string>

#include "frep/app/options.h"
#include "frep/scene/scene.h"
#include "hfc/ir/ir.h"

namespace frep {

struct RenderJob {
  std::string modelPath;
  std::string scenePath;  // "" when the defaults are used
  Scene scene;
  hfc::Program program;
};

// Adds --scene --size --method --param --object to a command's options.
void addJobOptions(OptionSpec& spec);

// Reads the scene, applies the overrides and compiles the model (diagnostics go to stderr).
// Throws UsageError or AppError with a complete message.
RenderJob prepareJob(const Args& args);

}  // namespace frep
