// Building the proxy (the cell faces between the search region and skippable space or the
// grid's edge, merged into rectangles per plane, each with its outward axis recorded),
// tracing packets against it, and the walk for divergent packets.
#include "cpu/skip_proxy.h"

#include <algorithm>
#include <cmath>

#include "render/camera.h"
#include "render/scene.h"

namespace frep::cpu {

namespace {
bool searchable(const hfc::SignGrid& g, hfc::CellSign skip, int i, int j, int k) {
  const int* n = g.dims();
  if (i < 0 || j < 0 || k < 0 || i >= n[0] || j >= n[1] || k >= n[2]) return false;
  return g.at(i, j, k) != skip;
}
}  // namespace

SkipProxy::SkipProxy(RTCDevice device, const hfc::SignGrid& grid, hfc::CellSign skip)
    : grid_(grid), skip_(skip), walker_(grid, skip) {
  const int* n = grid.dims();
  const float *lo = grid.lo(), *size = grid.cellSize();
  std::vector<float> verts;
  auto corner = [&](int i, int j, int k) {
    verts.push_back(lo[0] + static_cast<float>(i) * size[0]);
    verts.push_back(lo[1] + static_cast<float>(j) * size[1]);
    verts.push_back(lo[2] + static_cast<float>(k) * size[2]);
  };
  // Per axis, side and plane: the mask of faces (a searchable cell whose neighbour across
  // the plane is not), merged greedily into rectangles.
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    std::vector<char> mask(static_cast<size_t>(n[u]) * n[v]);
    for (int side = 0; side < 2; ++side)
      for (int plane = 0; plane < n[axis]; ++plane) {
        for (int b = 0; b < n[v]; ++b)
          for (int a = 0; a < n[u]; ++a) {
            int c[3];
            c[axis] = plane, c[u] = a, c[v] = b;
            int o[3] = {c[0], c[1], c[2]};
            o[axis] += side ? 1 : -1;
            mask[static_cast<size_t>(b) * n[u] + a] = searchable(grid, skip, c[0], c[1], c[2]) &&
                                                      !searchable(grid, skip, o[0], o[1], o[2]);
          }
        for (int b = 0; b < n[v]; ++b)
          for (int a = 0; a < n[u]; ++a) {
            if (!mask[static_cast<size_t>(b) * n[u] + a]) continue;
            int wa = 1, hb = 1;
            while (a + wa < n[u] && mask[static_cast<size_t>(b) * n[u] + a + wa]) ++wa;
            for (bool grow = true; grow && b + hb < n[v];) {
              for (int x = a; x < a + wa; ++x)
                grow = grow && mask[static_cast<size_t>(b + hb) * n[u] + x];
              if (grow) ++hb;
            }
            for (int y = b; y < b + hb; ++y)
              for (int x = a; x < a + wa; ++x) mask[static_cast<size_t>(y) * n[u] + x] = 0;
            for (int q = 0; q < 4; ++q) {
              int w[3];
              w[axis] = plane + side;
              w[u] = a + ((q == 1 || q == 2) ? wa : 0);
              w[v] = b + (q >= 2 ? hb : 0);
              corner(w[0], w[1], w[2]);
            }
            outward_.push_back(static_cast<signed char>(side ? axis + 1 : -(axis + 1)));
          }
      }
  }
  scene_ = rtcNewScene(device);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
  const size_t nq = outward_.size();
  if (nq > 0) {
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_QUAD);
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 4 * nq));
    std::copy(verts.begin(), verts.end(), vb);
    auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4, 4 * sizeof(unsigned), nq));
    for (size_t q = 0; q < 4 * nq; ++q) ib[q] = static_cast<unsigned>(q);
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene_, geom);
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(scene_);
}

SkipProxy::~SkipProxy() {
  if (scene_) rtcReleaseScene(scene_);
}

void SkipProxy::spans(const RayBatch& rays, float (*spans)[2 * kMaxSpans], int* nSpans,
                      Packet packet, float stopLength) const {
  if (packet == Packet::Divergent) {
    const hfc::SpanWalker::Rays r{rays.n,  rays.ox, rays.oy, rays.oz, rays.dx,
                                  rays.dy, rays.dz, rays.t0, rays.t1};
    walker_.walk(r, spans, nSpans, stopLength);
    return;
  }
  // Trace 1 from t0: the first face. Trace 2 (rays that start in the region and left it at
  // an exit face): the next entry face.
  alignas(64) int valid[16];
  RTCRayHit16 rh;
  bool startsInside[kMaxLanes];
  auto trace = [&](const float* tnear) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (int i = 0; i < 16; ++i) {
      const bool on = i < rays.n && tnear[i] <= rays.t1[i];
      valid[i] = on ? -1 : 0;
      const int s = on ? i : 0;
      rh.ray.org_x[i] = rays.ox[s], rh.ray.org_y[i] = rays.oy[s], rh.ray.org_z[i] = rays.oz[s];
      rh.ray.dir_x[i] = rays.dx[s], rh.ray.dir_y[i] = rays.dy[s], rh.ray.dir_z[i] = rays.dz[s];
      rh.ray.tnear[i] = on ? tnear[i] : 0.0f;
      rh.ray.tfar[i] = rays.t1[s];
      rh.ray.time[i] = 0, rh.ray.mask[i] = ~0u, rh.ray.id[i] = i, rh.ray.flags[i] = 0;
      rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, scene_, &ctx, &rh);
  };
  // Whether lane i's hit is an entry face (its outward normal against the ray).
  auto entering = [&](int i) {
    const int o = outward_[rh.hit.primID[i]];
    const float d = (o == 1 || o == -1)   ? rays.dx[i]
                    : (o == 2 || o == -2) ? rays.dy[i]
                                          : rays.dz[i];
    return (o > 0 ? d : -d) < 0;
  };
  // the cell just after t0 of every lane (SignGrid::at, its index arithmetic in one loop)
  float tnear[kMaxLanes];
  int cell[kMaxLanes];
  const float *lo = grid_.lo(), *inv = grid_.invCellSize();
  const int* dims = grid_.dims();
  const float nudge = 1e-4f * grid_.cellSize()[0];
  const int n = rays.n;
  const float *ox = rays.ox, *oy = rays.oy, *oz = rays.oz, *dx = rays.dx, *dy = rays.dy,
              *dz = rays.dz, *t0 = rays.t0;
  for (int i = 0; i < n; ++i) {
    const float t = t0[i] + nudge;
    const int cx = hfc::SignGrid::cellCoord((ox[i] + t * dx[i] - lo[0]) * inv[0], dims[0]);
    const int cy = hfc::SignGrid::cellCoord((oy[i] + t * dy[i] - lo[1]) * inv[1], dims[1]);
    const int cz = hfc::SignGrid::cellCoord((oz[i] + t * dz[i] - lo[2]) * inv[2], dims[2]);
    cell[i] = (cz * dims[1] + cy) * dims[0] + cx;
    tnear[i] = t0[i];
  }
  for (int i = 0; i < rays.n; ++i) startsInside[i] = grid_.atIndex(cell[i]) != skip_;
  trace(tnear);
  bool second = false;
  for (int i = 0; i < rays.n; ++i) {
    float* s = spans[i];
    const bool hit = rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
    const float th = rh.ray.tfar[i];
    tnear[i] = INFINITY;
    if (!startsInside[i]) {
      if (!hit) {
        nSpans[i] = 0;  // never enters the region
      } else {
        // an exit face first means an entry was missed in rounding: search it all
        s[0] = entering(i) ? th : rays.t0[i], s[1] = rays.t1[i], nSpans[i] = 1;
      }
    } else if (!hit || entering(i)) {
      s[0] = rays.t0[i], s[1] = rays.t1[i], nSpans[i] = 1;  // stays in (or rounding): all
    } else {
      s[0] = rays.t0[i], s[1] = th, nSpans[i] = 1;
      tnear[i] = th + 1e-5f * grid_.cellSize()[0] + 4e-7f * std::fabs(th);  // the next entry
      second = true;
    }
  }
  if (!second) return;
  trace(tnear);
  for (int i = 0; i < rays.n; ++i) {
    if (tnear[i] == INFINITY || rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
    // an exit face here: the entry was within the nudge past the first exit
    float* s = spans[i];
    s[2] = entering(i) ? rh.ray.tfar[i] : s[1], s[3] = rays.t1[i], nSpans[i] = 2;
  }
}

bool SkipProxy::prefilter(int* valid, const RTCRay16& ray, Vec3 boxMin, Vec3 boxMax, float step,
                          int maxSteps, Packet packet, float (*spansById)[2 * kMaxSpans],
                          int* nSpansById, int idCount, int* missStepsById) const {
  RayBatch rays;
  int lane[kMaxLanes];
  rays.n = 0;
  // every lane clipped as the model geometry clips it (user_geometry.cpp), in one loop
  float c0[16], c1[16];
  clipToBoxes(16, ray.org_x, ray.org_y, ray.org_z, ray.dir_x, ray.dir_y, ray.dir_z, boxMin, boxMax,
              c0, c1);
  for (int j = 0; j < 16; ++j) {
    if (valid[j] != -1) continue;
    const unsigned id = ray.id[j];
    if (id < static_cast<unsigned>(idCount)) nSpansById[id] = 0;
    const bool overlap = c0[j] <= c1[j];
    const float t0 = std::max(c0[j], ray.tnear[j]), t1 = std::min(c1[j], ray.tfar[j]);
    if (!overlap || !(t0 <= t1)) continue;  // Embree's callback skips it the same way
    const int i = rays.n++;
    lane[i] = j;
    rays.ox[i] = ray.org_x[j], rays.oy[i] = ray.org_y[j], rays.oz[i] = ray.org_z[j];
    rays.dx[i] = ray.dir_x[j], rays.dy[i] = ray.dir_y[j], rays.dz[i] = ray.dir_z[j];
    rays.t0[i] = t0, rays.t1[i] = t1;
  }
  float s[kMaxLanes][2 * kMaxSpans];
  int ns[kMaxLanes];
  // a cell proven to have the sign sought ends a walk (the search surely stops in it)
  if (rays.n > 0) this->spans(rays, s, ns, packet, 3 * step);
  for (int i = 0; i < rays.n; ++i) {
    const int j = lane[i];
    const unsigned id = ray.id[j];
    const bool stored = id < static_cast<unsigned>(idCount);
    if (stored) std::copy(s[i], s[i] + 2 * kMaxSpans, spansById[id]), nSpansById[id] = ns[i];
    if (ns[i] != 0) continue;
    valid[j] = 0;
    if (stored && missStepsById)
      missStepsById[id] = std::max(hfc::lastSampleIndex(rays.t0[i], rays.t1[i], step, maxSteps), 1);
  }
  for (int j = 0; j < 16; ++j)
    if (valid[j] == -1) return true;
  return false;
}

}  // namespace frep::cpu
