// The sign grid's search region as an Embree scene of its boundary faces, so that whole
// packets find where their search must begin in one traversal; packets whose rays go
// different ways (secondary rays) walk the grid instead (hfc::SpanWalker, same answer). For entry
// searches the region is the cells not proven outside, for exit searches (refracted rays inside the
// solid) the cells not proven inside. A ray that starts in skippable space begins at its first
// entry face; a ray that starts in the region (a ray leaving a surface) searches up to its first
// exit face and then from its next entry face. Everything in between has the proven sign, so
// the sign search finds the same bracket as the full search (docs/ray_methods.md, "Sign grid").
#pragma once

#include <embree3/rtcore.h>

#include <vector>

#include "cpu/ray_batch.h"
#include "hfc/methods/sign_grid.h"
#include "hfc/methods/span_walk.h"
#include "render/scene.h"

namespace frep::cpu {

class SkipProxy {
 public:
  // The grid must outlive the proxy. skip: Outside (entry searches) or Inside (exits).
  SkipProxy(RTCDevice device, const hfc::SignGrid& grid, hfc::CellSign skip);
  ~SkipProxy();
  SkipProxy(const SkipProxy&) = delete;
  SkipProxy& operator=(const SkipProxy&) = delete;

  static constexpr int kMaxSpans = cpu::kMaxSpans;
  // How a packet's spans are found. Coherent (primary rays from one eye): one or two Embree
  // traversals of the proxy for the whole packet. Divergent (secondary rays): the grid walk,
  // 16 lanes at a time, measured cheaper there than Embree's traversal of scattered rays.
  enum class Packet { Coherent, Divergent };
  // For each lane of rays (origin, unit direction, [t0, t1]): up to kMaxSpans spans [ta, tb]
  // (spans[i][0..3]) that hold every sample the search may not skip; nSpans[i] = 0: the ray
  // stays in skippable space. stopLength: SignGrid::searchSpans' (the walk only).
  void spans(const RayBatch& rays, float (*spans)[2 * kMaxSpans], int* nSpans, Packet packet,
             float stopLength = 0) const;
  long faces() const { return static_cast<long>(outward_.size()); }

  // Before a 16-wide packet is traced against the model over [boxMin, boxMax]: each valid
  // lane's spans, stored by its ray id (spansById[id], nSpansById[id], for ids below
  // idCount), and valid[lane] cleared where there are none: that lane cannot hit, and
  // missStepsById[id] (optional) gets what the full search would have counted for the steps
  // layer, with the method's step and maxSteps. Returns whether any lane is left to trace.
  bool prefilter(int* valid, const RTCRay16& ray, Vec3 boxMin, Vec3 boxMax, float step,
                 int maxSteps, Packet packet, float (*spansById)[2 * kMaxSpans], int* nSpansById,
                 int idCount, int* missStepsById = nullptr) const;

 private:
  const hfc::SignGrid& grid_;
  hfc::CellSign skip_;
  hfc::SpanWalker walker_;
  RTCScene scene_ = nullptr;
  std::vector<signed char> outward_;  // per face: +-(axis + 1), its outward normal
};

}  // namespace frep::cpu
