// `frep view MODEL.hf`: the interactive viewer (viewer/, docs/viewer.md) with the render
// command's job options, the backend choice and --script / --target-ms / --no-panel.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "app/backend.h"
#include "app/render_job.h"

namespace frep {

struct ViewOptions {
  JobOptions job;
  BackendChoice backend;
  std::string scriptPath;
  double targetMs = 33;
  bool noPanel = false;
};
CLI::App* addViewCommand(CLI::App& app, ViewOptions& o);
int runView(const ViewOptions& o);

}  // namespace frep
