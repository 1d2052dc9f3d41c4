// The sign grid's search region (the cells not proven outside) as an Embree scene of its
// boundary faces, so that whole packets find where their search must begin in one traversal:
// a ray that starts in skippable space begins at its first entry face; a ray that starts in
// the region (a shadow or reflection ray leaving a surface) searches up to its first exit
// face and then from its next entry face. Everything in between is proven outside, so the
// sign search finds the same bracket as the full search (docs/ray_methods.md, "Sign grid").
#pragma once

#include <embree3/rtcore.h>

#include <vector>

#include "cpu/ray_batch.h"
#include "hfc/methods/sign_grid.h"

namespace frep::cpu {

class SkipProxy {
 public:
  // The grid must outlive the proxy.
  SkipProxy(RTCDevice device, const hfc::SignGrid& grid);
  ~SkipProxy();
  SkipProxy(const SkipProxy&) = delete;
  SkipProxy& operator=(const SkipProxy&) = delete;

  static constexpr int kMaxSpans = 2;
  // For each lane of rays (origin, unit direction, [t0, t1]): up to kMaxSpans spans [ta, tb]
  // (spans[i][0..3]) that hold every sample the entry search may not skip; nSpans[i] = 0:
  // the ray stays in proven-outside space.
  void spans(const RayBatch& rays, float (*spans)[2 * kMaxSpans], int* nSpans) const;
  long faces() const { return static_cast<long>(outward_.size()); }

 private:
  const hfc::SignGrid& grid_;
  RTCScene scene_ = nullptr;
  std::vector<signed char> outward_;  // per face: +-(axis + 1), its outward normal
};

}  // namespace frep::cpu
