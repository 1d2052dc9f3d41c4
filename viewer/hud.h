// The heads-up display: frame time and rate, the scale, the device, the method and why, the
// share of hit pixels and the warning counts. Drawn by the panel and logged to stderr (one
// line a frame, `view: frame ...`), which is how scripted tests read the viewer's state.
#pragma once

#include <string>

#include "render/frame.h"
#include "render/renderer.h"

namespace frep::viewer {

struct HudState {
  double scale = 1;
  double ms = 0;      // the backend's frame time (wall clock, read-back included)
  double gpuMs = -1;  // GL timer query of the frame (GPU backend); -1 without one
  int width = 0, height = 0;
  std::string backend, device, method, methodReason;
  double hitShare = 0;
  long loopCapHits = 0, stackOverflows = 0;
  long nonFinite = 0;     // pixels whose NaN or inf colour channels were made 0
  long envNonFinite = 0;  // environment texels that were NaN or inf (read as 0)
  std::string envPath;    // that environment map
  long frames = 0;
  double seconds = 0;  // when the frame was taken, seconds since the session started
  std::string error;   // the last reload's diagnostic, while it stands

  void update(const Frame& f, const RenderInfo& info, double scale, double gpuMs = -1);
};

// "view: frame N scale=S size=WxH ms=M fps=F [gl_ms=G] hit=H% method=... loopcap=L overflow=O
// nan=N [env_nan=E] t=SECONDS backend=B device=D"
std::string hudLine(const HudState& h);

}  // namespace frep::viewer
