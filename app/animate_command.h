// `frep animate`: the frames of a time-dependent model (a parameter a[k] varied from LO to HI,
// optionally the camera orbiting the target), one image file per frame, written atomically and
// resumed: a frame whose file already reads back whole is not rendered again
// (docs/frep_command.md).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "app/backend.h"
#include "app/render_job.h"

namespace frep {

struct AnimateOptions {
  JobOptions job;
  BackendChoice backend;
  int varyIndex = 0;  // k of a[k], 1-based
  double varyLo = 0, varyHi = 0;
  double orbitDeg = 0;         // the camera turns by orbitDeg * i / count at frame i
  int count = 0;               // frames in the whole animation
  int first = 0, end = -1;     // the slice [first, end) to render; end -1: to count
  std::string outDir;          // DIR/frame_0000.exr ...
  std::string format = "exr";  // exr | png
  std::string video;           // "" for none, else the ffmpeg output (e.g. out.mp4)
  double fps = 24;             // of the video
};

CLI::App* addAnimateCommand(CLI::App& app, AnimateOptions& o);
int runAnimate(const AnimateOptions& o);

}  // namespace frep
