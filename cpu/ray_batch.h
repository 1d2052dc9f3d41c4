// A batch of up to kMaxLanes rays in structure-of-arrays form, as the Embree callbacks hand
// them to a surface kernel, and the kernel interface itself. A kernel owns one evaluator and
// its scratch memory: one per rendering thread, never shared.
#pragma once

#include <cstdint>
#include <vector>

#include "render/scene.h"

namespace frep::cpu {

constexpr int kMaxLanes = 16;  // Embree's widest packet
constexpr int kMaxSpans = 2;   // sign-grid spans per ray (SkipProxy)

struct RayBatch {
  int n = 0;  // lanes in use, 0..kMaxLanes
  // Inputs: origin, unit direction and the parameter range [t0, t1] already clipped to the
  // scene box and the ray's [tnear, tfar] (t0 <= t1 for every lane).
  float ox[kMaxLanes], oy[kMaxLanes], oz[kMaxLanes];
  float dx[kMaxLanes], dy[kMaxLanes], dz[kMaxLanes];
  float t0[kMaxLanes], t1[kMaxLanes];
  // Occlusion only (shadow rays): whether there is an entry, not where. The kernel may skip
  // the refinement; t is then only somewhere in the entry's bracket.
  bool anyHit = false;
  // Exit search (refracted rays inside the solid): the first t where f leaves the solid
  // (f < 0 or no value) instead of the first entry; brackets then have f(a) >= 0 > f(b).
  // Only with deferRefine (the caller refines exits itself).
  bool seekExit = false;
  // Deferred refinement (SurfaceKernel::canDefer): bracketed entries come back unrefined,
  // t = b with the bracket in a/fa/fb and no normal; refineEntries finishes them later, in
  // bigger batches. A hit at t0 comes back with a = b = t0.
  bool deferRefine = false;
  // Optional (haveSpans): where each lane's sign search must sample, as SkipProxy::spans
  // gives it ([ta, tb] pairs; nSpans 0: nowhere). Without them the kernel finds its own.
  bool haveSpans = false;
  const float* spans[kMaxLanes];
  int nSpans[kMaxLanes];
  // Outputs: hit flag, ray parameter of the hit, unit outward normal, sign-search steps.
  bool hit[kMaxLanes];
  float t[kMaxLanes];
  float nx[kMaxLanes], ny[kMaxLanes], nz[kMaxLanes];
  int steps[kMaxLanes];
  float a[kMaxLanes], fa[kMaxLanes], fb[kMaxLanes];  // deferRefine only
};

// Entries found by the sign search, waiting for refinement: any number of rays in SoA form.
// In: origin, unit direction, bracket [a, b] with fa = f(a) < 0 <= f(b) = fb (a == b: a hit
// at t0, nothing to refine). Out: t and the unit normal.
struct EntrySet {
  int n = 0;
  const float *ox, *oy, *oz, *dx, *dy, *dz;
  float *a, *fa, *b, *fb;
  float *t, *nx, *ny, *nz;
};

// Counters a kernel accumulates; the renderer sums them over threads.
struct KernelStats {
  long loopCapHits = 0;           // evaluator calls in which a while loop stopped at its cap
  long maxStepMisses = 0;         // rays that gave up at MethodParams::maxSteps
  long points = 0;                // points evaluated (all evaluator calls)
  long paddedPoints = 0;          // the same rounded up to the evaluator's chunk sizes
  long searchSteps = 0;           // sign-search steps the method needed (sum of steps)
  long calls = 0;                 // evaluator calls
  long ops = 0;                   // ops the evaluated points' tapes ran (pruned tapes: theirs)
  long instructions = 0;          // tape instructions the evaluations ran
  long gradientPoints = 0;        // of the points, those evaluated with their gradient
  long gradientInstructions = 0;  // instructions their gradient tapes ran
};

class SurfaceKernel {
 public:
  virtual ~SurfaceKernel() = default;
  // Method settings and run-time parameters a[1..] (missing entries are 0) for the next
  // intersect calls; called once per frame.
  virtual void prepare(const MethodParams& method, const std::vector<double>& params) = 0;
  // The first entry (f rising through 0 along the ray, docs/ray_methods.md) in each lane.
  virtual void intersect(RayBatch& rays) = 0;
  // The model colour s[1..3] at n points (only called when the program's sDim >= 3).
  virtual void colors(const float* xs, const float* ys, const float* zs, float* r, float* g,
                      float* b, int n) = 0;
  // Whether intersect honours RayBatch::deferRefine, and the refinement it then leaves for
  // later.
  virtual bool canDefer() const { return false; }
  virtual void refineEntries(EntrySet& entries) {}
  KernelStats& stats() { return stats_; }

 protected:
  KernelStats stats_;
};

}  // namespace frep::cpu
