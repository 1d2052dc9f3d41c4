// The analytic and interval methods as an Embree surface kernel: a packet's lanes go to the
// thread's RaySearch::findMany (the fast analytic search takes them all at once, the others
// one by one; no deferral), then the hit lanes' normals are computed in one call. Steps
// layer: candidate roots (analytic) or interval pops.
#pragma once

#include "cpu/ray_batch.h"
#include "cpu/ray_search.h"

namespace frep::cpu {

class MethodKernel : public SurfaceKernel {
 public:
  // search: the thread's searcher, prepared by the renderer for the frame (not owned).
  explicit MethodKernel(RaySearch& search) : search_(search) {}
  void prepare(const MethodParams&, const std::vector<double>&) override {}
  void intersect(RayBatch& rays) override;
  void colors(const float* xs, const float* ys, const float* zs, float* r, float* g, float* b,
              int n) override {
    search_.colors(xs, ys, zs, r, g, b, n);
  }

 private:
  RaySearch& search_;
};

}  // namespace frep::cpu
