// Frame, tile, pixel: primary rays in coherent 4x4 packets (rtcIntersect16) per 16x16 tile,
// then shading of the tile's hits (model colour batched through the kernel). Tiles are
// spread over worker threads, each with FTZ/DAZ set and its own kernel.
#pragma once

#include <embree3/rtcore.h>

#include <vector>

#include "cpu/ray_batch.h"
#include "render/camera.h"
#include "render/frame.h"
#include "render/scene.h"

namespace frep::cpu {

constexpr int kTileSize = 16;
constexpr int kPacketSide = 4;  // 4x4 = 16 lanes

struct FrameJob {
  const Scene* scene = nullptr;
  CameraFrame camera;
  RTCScene rtcScene = nullptr;
  // The pixels rendered (renderWindow(*scene)); the frame is sized to it. Tiles and packets
  // stay on the full image's grid, so a pixel is traced as in the whole render.
  PixelWindow window;
  Frame* frame = nullptr;                  // already sized to window.width x window.height
  bool modelColor = false;                 // program sDim >= 3: colour from s[1..3]
  const class SkipProxy* proxy = nullptr;  // sign-grid proxy: packets are prefiltered with it
  // Whether hits get their local colour here; false when the secondary pass shades them
  // (it sets colour channels 0-2 of every hit pixel; the hit pixels' alpha is set here).
  bool shadeHits = true;
};

// Renders tile (tx, ty) of the full image (its part inside the job's window) with one kernel.
void renderTile(SurfaceKernel& kernel, const FrameJob& job, int tx, int ty);

// Renders every tile the window touches, on as many threads as there are kernels (one kernel per
// thread).
void renderAllTiles(const std::vector<SurfaceKernel*>& kernels, const FrameJob& job);

}  // namespace frep::cpu
