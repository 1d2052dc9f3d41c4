// The secondary-ray pass of the CPU renderer (docs/secondary_rays.md, line by line): after
// the first-hit pass has filled the frame's layers, every hit pixel gets its shadow rays
// (rtcOccluded through the model geometry's occluded callback), its reflection chain and its
// refraction through the solid (exit search with the sign roles swapped), and its colour is
// recombined with Schlick's Fresnel weights. The other layers are left as the first-hit pass
// wrote them.
#pragma once

#include <embree3/rtcore.h>

#include <vector>

#include "cpu/ray_batch.h"
#include "cpu/ray_search.h"
#include "render/camera.h"
#include "render/environment.h"
#include "render/frame.h"
#include "render/scene.h"

namespace frep::cpu {

class SkipProxy;

struct SecondaryJob {
  const Scene* scene = nullptr;
  CameraFrame camera;
  RTCScene rtcScene = nullptr;
  PixelWindow window;                     // the pixels the frame holds (renderWindow(*scene))
  Frame* frame = nullptr;                 // sized to the window
  bool modelColor = false;                // program sDim >= 3: colour from s[1..3]
  const EnvironmentMap* env = nullptr;    // empty: the procedural default
  const SkipProxy* entryProxy = nullptr;  // sign-grid proxies (fast approx): entry searches
  const SkipProxy* exitProxy = nullptr;   // and exit searches
};

// One rendering thread's tools: the kernel the Embree callbacks use for entries (shadow and
// reflected rays) and the searcher for exits and colours, both prepared for the frame.
struct SecondaryWorker {
  SurfaceKernel* kernel = nullptr;
  RaySearch* search = nullptr;
};

// Whether the scene asks for any secondary ray (otherwise the pass is skipped).
bool wantsSecondaryRays(const Scene& s);

// Runs the pass over every hit pixel, one thread per worker.
void shadeSecondary(const std::vector<SecondaryWorker>& workers, const SecondaryJob& job);

}  // namespace frep::cpu
