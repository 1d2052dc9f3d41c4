// The frames of an animation: frame i's scene (a[k] and the orbiting camera), its file name,
// and whether a frame file already on disk reads back whole (the resume test).
#pragma once

#include <string>

#include "render/scene.h"

namespace frep {

struct AnimationPlan {
  Scene base;         // the scene of the job, frame 0's camera
  int varyIndex = 1;  // k of a[k], 1-based
  double lo = 0, hi = 0;
  double orbitDeg = 0;
  int count = 1;
  std::string dir;
  std::string extension = ".exr";
};

// a[k] of frame i: lo + (hi - lo) * i / (count - 1) (lo for a one-frame animation).
double varyValue(const AnimationPlan& p, int i);

// Frame i's scene: the base with a[k] set and, with an orbit, the camera turned by
// orbitDeg * i / count about the axis through the target along the camera's up vector.
Scene frameScene(const AnimationPlan& p, int i);

// DIR/frame_NNNN.EXT, with at least four digits (more when count needs them).
std::string framePath(const AnimationPlan& p, int i);
// The printf pattern of the frame names inside DIR (frame_%04d.exr), for ffmpeg.
std::string framePattern(const AnimationPlan& p);

// Whether path holds a whole frame of width x height: the file exists and its image reads back
// completely at that size.
bool frameComplete(const std::string& path, int width, int height);

}  // namespace frep
