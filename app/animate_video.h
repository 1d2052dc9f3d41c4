// `frep animate --video`: the frame files assembled into a video by ffmpeg, when it is
// installed.
#pragma once

#include <string>

namespace frep {

// Whether an ffmpeg executable is on PATH.
bool ffmpegAvailable();

// The message for a --video without ffmpeg.
std::string ffmpegMissingMessage();

// Runs ffmpeg on DIR/pattern (a printf pattern such as frame_%04d.png) at fps frames per
// second into `video`. Throws AppError when ffmpeg fails.
void assembleVideo(const std::string& dir, const std::string& pattern, double fps,
                   const std::string& video);

}  // namespace frep
