// Tile rendering and the worker threads (see tile_renderer.h). A tile goes through four
// phases: its 4x4 packets of primary rays are made, traced (after the sign-grid proxy's
// prefilter) and sorted into misses and hits; then the hits are refined together and
// written, and last shaded.
#include "cpu/tile_renderer.h"

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "cpu/skip_proxy.h"
#include "cpu/user_geometry.h"
#include "render/shading.h"

namespace frep::cpu {

namespace {
constexpr int kTilePixels = kTileSize * kTileSize;

// The pixels [x0, x1) x [y0, y1) of one tile (clipped to the window); (gx, gy) is the tile's
// corner on the full image's grid, where its packets start and its ray ids count from.
struct TileRect {
  int x0, y0, x1, y1;
  int gx, gy;
};

// The frame's index of full-image pixel (px, py).
size_t framePixel(const FrameJob& job, int px, int py) {
  return static_cast<size_t>(py - job.window.y) * job.window.width + (px - job.window.x);
}

// What the Embree callbacks fill while a tile is traced, by ray id (the pixel's place in the
// tile): sign-search steps, the deferred brackets and the proxy's spans.
struct TileTrace {
  TileTrace(SurfaceKernel& kernel, bool withSpans) : defer(kernel.canDefer()) {
    initTraceContext(tc, kernel, steps, kTilePixels);
    // The tile's primary hits are refined together after tracing (one evaluator call per
    // Newton iteration for up to 256 rays instead of 16) when the kernel can defer.
    if (defer) tc.pending = pending;
    // With a sign-grid proxy: each packet's spans first; lanes without any cannot hit and
    // are not traced against the model at all.
    if (withSpans) tc.spans = spans, tc.nSpans = nSpans;
  }
  TileTrace(const TileTrace&) = delete;  // tc points into the arrays
  TileTrace& operator=(const TileTrace&) = delete;

  const bool defer;
  int steps[kTilePixels] = {};
  PendingEntry pending[kTilePixels];
  float spans[kTilePixels][2 * kMaxSpans];
  int nSpans[kTilePixels];
  TraceContext tc;
};

// The tile's hits in structure-of-arrays form, from tracing to shading.
struct TileHits {
  int n = 0;
  int pixel[kTilePixels];
  float ox[kTilePixels], oy[kTilePixels], oz[kTilePixels];
  float dx[kTilePixels], dy[kTilePixels], dz[kTilePixels];
  float t[kTilePixels], nx[kTilePixels], ny[kTilePixels], nz[kTilePixels];
  float a[kTilePixels], fa[kTilePixels], b[kTilePixels], fb[kTilePixels];  // deferred
  float x[kTilePixels], y[kTilePixels], z[kTilePixels];
  float r[kTilePixels], g[kTilePixels], bl[kTilePixels];
};

// The primary rays of the packet whose top-left pixel is (bx, by); lanes outside the tile
// are invalid (valid[j] == 0) and point along +z.
void primaryPacket(const FrameJob& job, const TileRect& tile, int bx, int by, RTCRayHit16& rh,
                   int valid[16]) {
  const Scene& s = *job.scene;
  int pxs[16], pys[16];
  for (int j = 0; j < 16; ++j) pxs[j] = bx + j % kPacketSide, pys[j] = by + j / kPacketSide;
  primaryDirections(job.camera, pxs, pys, 16, s.width, s.height, rh.ray.dir_x, rh.ray.dir_y,
                    rh.ray.dir_z);
  for (int j = 0; j < 16; ++j) {
    const int px = pxs[j], py = pys[j];
    valid[j] = (px >= tile.x0 && px < tile.x1 && py >= tile.y0 && py < tile.y1) ? -1 : 0;
    if (!valid[j]) rh.ray.dir_x[j] = 0, rh.ray.dir_y[j] = 0, rh.ray.dir_z[j] = 1;
    rh.ray.org_x[j] = job.camera.eye[0];
    rh.ray.org_y[j] = job.camera.eye[1];
    rh.ray.org_z[j] = job.camera.eye[2];
    rh.ray.tnear[j] = 0.0f;
    rh.ray.tfar[j] = INFINITY;
    rh.ray.time[j] = 0.0f;
    rh.ray.mask[j] = 0xFFFFFFFFu;
    rh.ray.id[j] = static_cast<unsigned>((py - tile.gy) * kTileSize + (px - tile.gx));
    rh.ray.flags[j] = 0;
    rh.hit.geomID[j] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][j] = RTC_INVALID_GEOMETRY_ID;
  }
}

// Traces the packet's valid lanes, those the proxy leaves (all of them without a proxy).
void tracePacket(const FrameJob& job, TileTrace& trace, RTCRayHit16& rh, const int valid[16]) {
  const Scene& s = *job.scene;
  alignas(64) int traced[16];
  std::copy(valid, valid + 16, traced);
  const bool any = !job.proxy ||
                   job.proxy->prefilter(traced, rh.ray, s.boxMin, s.boxMax, s.method.step,
                                        std::max(s.method.maxSteps, 1), SkipProxy::Packet::Coherent,
                                        trace.spans, trace.nSpans, kTilePixels, trace.steps);
  if (any) rtcIntersect16(traced, job.rtcScene, &trace.tc.context, &rh);
}

// The packet's results: a miss is written (background colour) now, a hit is queued in hits.
void collectPacket(const FrameJob& job, int bx, int by, const RTCRayHit16& rh, const int valid[16],
                   const TileTrace& trace, TileHits& hits) {
  const Scene& s = *job.scene;
  Frame& fr = *job.frame;
  for (int j = 0; j < 16; ++j) {
    if (!valid[j]) continue;
    const int px = bx + j % kPacketSide, py = by + j / kPacketSide;
    const size_t pix = framePixel(job, px, py);
    fr.steps[pix] = static_cast<float>(trace.steps[rh.ray.id[j]]);
    Vec3 d{rh.ray.dir_x[j], rh.ray.dir_y[j], rh.ray.dir_z[j]};
    if (rh.hit.geomID[j] == RTC_INVALID_GEOMETRY_ID) {
      Vec3 bg = backgroundColor(s, d);
      fr.depth[pix] = INFINITY;
      fr.hit[pix] = 0.0f;
      for (int k = 0; k < 3; ++k) fr.normal[3 * pix + k] = 0.0f, fr.color[4 * pix + k] = bg[k];
      fr.color[4 * pix + 3] = 1.0f;
      continue;
    }
    const int q = hits.n++;
    hits.pixel[q] = static_cast<int>(pix);
    hits.ox[q] = rh.ray.org_x[j], hits.oy[q] = rh.ray.org_y[j], hits.oz[q] = rh.ray.org_z[j];
    hits.dx[q] = d[0], hits.dy[q] = d[1], hits.dz[q] = d[2];
    hits.t[q] = rh.ray.tfar[j];
    hits.nx[q] = rh.hit.Ng_x[j], hits.ny[q] = rh.hit.Ng_y[j], hits.nz[q] = rh.hit.Ng_z[j];
    if (trace.defer) {
      const PendingEntry& pe = trace.pending[rh.ray.id[j]];
      hits.a[q] = pe.a, hits.fa[q] = pe.fa, hits.b[q] = hits.t[q], hits.fb[q] = pe.fb;
    }
  }
}

// Refines the deferred hits (all at once), writes depth, hit flag and normal, and computes
// the hit points.
void finishHits(SurfaceKernel& kernel, bool defer, Frame& fr, TileHits& hits) {
  if (defer) {
    EntrySet e{hits.n,  hits.ox, hits.oy, hits.oz, hits.dx, hits.dy, hits.dz, hits.a,
               hits.fa, hits.b,  hits.fb, hits.t,  hits.nx, hits.ny, hits.nz};
    kernel.refineEntries(e);
  }
  for (int q = 0; q < hits.n; ++q) {
    const size_t pix = static_cast<size_t>(hits.pixel[q]);
    const float t = hits.t[q];
    fr.depth[pix] = t;
    fr.hit[pix] = 1.0f;
    fr.normal[3 * pix] = hits.nx[q], fr.normal[3 * pix + 1] = hits.ny[q];
    fr.normal[3 * pix + 2] = hits.nz[q];
    hits.x[q] = hits.ox[q] + t * hits.dx[q];
    hits.y[q] = hits.oy[q] + t * hits.dy[q];
    hits.z[q] = hits.oz[q] + t * hits.dz[q];
  }
}

// The hits' local colour (Blinn-Phong; the model's colour batched through the kernel).
void shadeHits(SurfaceKernel& kernel, const FrameJob& job, TileHits& hits) {
  const Scene& s = *job.scene;
  Frame& fr = *job.frame;
  if (job.modelColor) kernel.colors(hits.x, hits.y, hits.z, hits.r, hits.g, hits.bl, hits.n);
  for (int q = 0; q < hits.n; ++q) {
    Vec3 base = s.material.color;
    if (job.modelColor)
      base = {std::clamp(hits.r[q], 0.0f, 1.0f), std::clamp(hits.g[q], 0.0f, 1.0f),
              std::clamp(hits.bl[q], 0.0f, 1.0f)};
    Vec3 c = shadeBlinnPhong(s, Vec3{hits.x[q], hits.y[q], hits.z[q]},
                             Vec3{hits.nx[q], hits.ny[q], hits.nz[q]},
                             Vec3{hits.dx[q], hits.dy[q], hits.dz[q]}, base);
    const size_t pix = static_cast<size_t>(hits.pixel[q]);
    for (int k = 0; k < 3; ++k) fr.color[4 * pix + k] = c[k];
    fr.color[4 * pix + 3] = 1.0f;
  }
}

}  // namespace

void renderTile(SurfaceKernel& kernel, const FrameJob& job, int tx, int ty) {
  const PixelWindow& w = job.window;
  const int gx = tx * kTileSize, gy = ty * kTileSize;
  const TileRect tile{std::max(gx, w.x),
                      std::max(gy, w.y),
                      std::min(gx + kTileSize, w.x + w.width),
                      std::min(gy + kTileSize, w.y + w.height),
                      gx,
                      gy};
  TileTrace trace(kernel, job.proxy != nullptr);
  TileHits hits;
  for (int by = gy; by < tile.y1; by += kPacketSide) {
    if (by + kPacketSide <= tile.y0) continue;  // a packet row above the window
    for (int bx = gx; bx < tile.x1; bx += kPacketSide) {
      if (bx + kPacketSide <= tile.x0) continue;
      RTCRayHit16 rh;
      alignas(64) int valid[16];
      primaryPacket(job, tile, bx, by, rh, valid);
      tracePacket(job, trace, rh, valid);
      collectPacket(job, bx, by, rh, valid, trace, hits);
    }
  }
  if (hits.n == 0) return;
  finishHits(kernel, trace.defer, *job.frame, hits);
  if (job.shadeHits) {
    shadeHits(kernel, job, hits);
  } else {  // the secondary pass colours them; alpha here
    for (int q = 0; q < hits.n; ++q)
      job.frame->color[4 * static_cast<size_t>(hits.pixel[q]) + 3] = 1.0f;
  }
}

void renderAllTiles(const std::vector<SurfaceKernel*>& kernels, const FrameJob& job) {
  const PixelWindow& w = job.window;
  const int tx0 = w.x / kTileSize, ty0 = w.y / kTileSize;
  const int tilesX = (w.x + w.width + kTileSize - 1) / kTileSize - tx0;
  const int tilesY = (w.y + w.height + kTileSize - 1) / kTileSize - ty0;
  const int tiles = tilesX * tilesY;
  std::atomic<int> next{0};
  std::mutex errorMutex;
  std::exception_ptr error;
  auto worker = [&](SurfaceKernel* kernel) {
    // Denormals are flushed in every rendering thread (as Embree asks); threads are ours.
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    try {
      for (int t = next.fetch_add(1); t < tiles; t = next.fetch_add(1))
        renderTile(*kernel, job, tx0 + t % tilesX, ty0 + t / tilesX);
    } catch (...) {
      next = tiles;  // the others stop after their current tile
      std::lock_guard<std::mutex> lock(errorMutex);
      if (!error) error = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  const int n = std::min<int>(static_cast<int>(kernels.size()), tiles);
  threads.reserve(n);
  for (int i = 0; i < n; ++i) threads.emplace_back(worker, kernels[i]);
  for (auto& th : threads) th.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace frep::cpu
