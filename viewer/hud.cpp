// The HUD state from a finished frame, and its log line.
#include "viewer/hud.h"

#include <cstdio>

namespace frep::viewer {

void HudState::update(const Frame& f, const RenderInfo& info, double s, double gl) {
  scale = s;
  gpuMs = gl;
  ms = info.milliseconds;
  width = f.width, height = f.height;
  device = info.device;
  method = info.methodUsed;
  methodReason = info.methodReason;
  double n = 0;
  for (float h : f.hit) n += h > 0.5f;
  hitShare = f.pixels() ? n / f.pixels() : 0;
  loopCapHits = info.loopCapHits;
  stackOverflows = info.stackOverflows;
  nonFinite = info.nonFiniteSamples;
  envNonFinite = info.environmentNonFinite;
  envPath = info.environmentPath;
  ++frames;
}

std::string hudLine(const HudState& h) {
  char b[256];
  std::snprintf(b, sizeof b, "view: frame %ld scale=%.3f size=%dx%d ms=%.2f fps=%.1f hit=%.2f%%",
                h.frames, h.scale, h.width, h.height, h.ms, h.ms > 0 ? 1000.0 / h.ms : 0.0,
                100.0 * h.hitShare);
  std::string s = b;
  if (h.gpuMs >= 0) {
    std::snprintf(b, sizeof b, " gl_ms=%.2f", h.gpuMs);
    s.insert(s.find(" hit="), b);
  }
  s += " method=" + h.method;
  if (!h.methodReason.empty()) s += " (" + h.methodReason + ")";
  s += " loopcap=" + std::to_string(h.loopCapHits) +
       " overflow=" + std::to_string(h.stackOverflows) + " nan=" + std::to_string(h.nonFinite);
  if (h.envNonFinite) s += " env_nan=" + std::to_string(h.envNonFinite);
  std::snprintf(b, sizeof b, " t=%.3f", h.seconds);
  s += b;
  s += " backend=" + h.backend + " device=" + h.device;
  return s;
}

}  // namespace frep::viewer
