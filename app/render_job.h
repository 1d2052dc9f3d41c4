// What `frep render` and `frep validate` share: the model compiled by hfc and the scene
// (scene file, then command-line overrides), ready for a backend.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hfc/ir/ir.h"
#include "render/auto_frame.h"
#include "render/scene.h"

namespace frep {

// The job's command line: the model and the overrides of the scene, already typed.
struct JobOptions {
  std::string modelPath;
  std::string scenePath;  // "" to look for MODEL.scene (scene_file.h findSceneFor)
  std::string object;     // "" for the compiler's default object
  std::optional<std::pair<int, int>> size;
  std::optional<Method> method;
  std::optional<std::vector<double>> params;
};

// Adds MODEL and --scene --size --method --param --object to a command.
void addJobOptions(CLI::App& cmd, JobOptions& o);

struct RenderJob {
  std::string modelPath;
  std::string scenePath;  // "" when the defaults are used
  Scene scene;
  hfc::Program program;
  bool framed = false;  // the auto camera framed the model (scene.box is the framed box)
  Framing framing;
};

// Reads the scene, applies the overrides and compiles the model (diagnostics go to stderr).
// Throws AppError with a complete message.
RenderJob prepareJob(const JobOptions& o);

}  // namespace frep
