// The FRep model as one Embree user geometry whose bounds are the scene box, in the style of
// Embree's user_geometry tutorial: bounds, intersect and occluded callbacks. The callbacks
// take the per-thread SurfaceKernel from the intersect context, so one Embree scene serves
// every rendering thread.
#pragma once

#include <embree3/rtcore.h>

#include "cpu/embree_device.h"
#include "cpu/ray_batch.h"
#include "render/scene.h"

namespace frep::cpu {

// What a trace call passes to the callbacks. Ray directions must be unit (the method steps
// in world units along the ray).
// A primary hit whose refinement was deferred: the bracket [a, tfar] of the entry.
struct PendingEntry {
  float a, fa, fb;
};

struct TraceContext {
  RTCIntersectContext context;  // first member: Embree hands the callbacks this address
  SurfaceKernel* kernel = nullptr;
  int* steps = nullptr;  // optional: steps[ray.id] = sign-search steps, hit or miss
  int stepsSize = 0;     // entries in steps and pending (ids outside are ignored)
  // Optional (kernels that canDefer): hits come back at the end of their bracket, with the
  // bracket in pending[ray.id] and no normal, for SurfaceKernel::refineEntries.
  PendingEntry* pending = nullptr;
  // Optional: each ray's sign-grid spans (spans[id], nSpans[id], ids below stepsSize), found
  // before the trace by SkipProxy::prefilter.
  const float (*spans)[2 * kMaxSpans] = nullptr;
  const int* nSpans = nullptr;
};

void initTraceContext(TraceContext& tc, SurfaceKernel& kernel, int* steps = nullptr,
                      int stepsSize = 0, bool coherent = true);

// An Embree scene holding the model geometry over [boxMin, boxMax].
class ModelScene {
 public:
  ModelScene(EmbreeDevice& device, Vec3 boxMin, Vec3 boxMax);
  ~ModelScene();
  ModelScene(const ModelScene&) = delete;
  ModelScene& operator=(const ModelScene&) = delete;

  RTCScene get() const { return scene_; }
  unsigned geomID() const { return geomID_; }
  Vec3 boxMin() const { return box_.lo; }
  Vec3 boxMax() const { return box_.hi; }

  struct Box {
    Vec3 lo, hi;
  };

 private:
  Box box_;  // the geometry's user data: must outlive the scene
  RTCScene scene_ = nullptr;
  unsigned geomID_ = 0;
};

}  // namespace frep::cpu
