// One ray at a time, any method, either direction: the search the analytic and interval
// kernels run per lane, and the exit search of refracted rays (docs/secondary_rays.md) for
// every method, approx included (the sign search with the sign roles swapped). Fast mode
// computes in float on the batch evaluator (the analytic solver in float, the interval
// enclosures in double as the evaluator gives them); reference mode in double on the point
// and gradient evaluators. One per rendering thread, never shared.
#pragma once

#include <cmath>
#include <memory>
#include <vector>

#include "hfc/batch/batch_evaluator.h"
#include "hfc/eval/evaluators.h"
#include "hfc/ir/ir.h"
#include "hfc/methods/analytic.h"
#include "hfc/methods/analytic_packet.h"
#include "hfc/methods/double_resample.h"
#include "render/scene.h"

namespace frep::cpu {

struct SearchHit {
  bool hit = false;
  float t = INFINITY;
  Vec3 n{0, 0, 0};  // unit outward normal (only when asked for)
  int steps = 0;    // sign-search steps, candidate roots or interval pops
};

struct SearchStats {
  long stackOverflows = 0;  // interval: full-stack events
  long maxStepMisses = 0;   // approx: rays stopped at maxSteps
  long loopCapHits = 0;     // batch evaluator calls that hit a loop cap
};

class RaySearch {
 public:
  explicit RaySearch(const hfc::Program& program);
  // method: resolved (method_select.h), never Auto. model: the analytic model for
  // Method::Analytic (kept by pointer; must outlive the frame). reference: double precision;
  // approx with step/8 and tolerance 1e-7.
  void prepare(Method method, bool reference, const MethodParams& mp,
               const std::vector<double>& params, const hfc::AnalyticModel* model);
  // The first t in [t0, t1] where o + t d enters the solid (seekExit false) or leaves it.
  // withNormal: also the outward normal at the hit.
  SearchHit find(Vec3 o, Vec3 d, float t0, float t1, bool seekExit, bool withNormal = true);
  // find() without normals for n rays in structure-of-arrays form: hit[i], t[i] (INFINITY
  // on a miss) and steps[i]. The fast analytic search takes 16 rays per AnalyticPacket call
  // (the same hits); the other methods search ray by ray.
  void findMany(int n, const float* ox, const float* oy, const float* oz, const float* dx,
                const float* dy, const float* dz, const float* t0, const float* t1, bool seekExit,
                bool* hit, float* t, int* steps);
  // Outward unit normals at n points (gradient or central differences, per MethodParams);
  // a degenerate gradient gives -d.
  void normals(int n, const float* px, const float* py, const float* pz, const float* dx,
               const float* dy, const float* dz, float* nx, float* ny, float* nz);
  Vec3 normalAt(Vec3 p, Vec3 d);
  // Fast approx only: steps 1-2 of the search (no refinement). True when found, with the
  // bracket [a, b] (found at b, not at a; a == b: found at t0) and f at both ends.
  bool approxBracket(Vec3 o, Vec3 d, float t0, float t1, bool seekExit, float& a, float& fa,
                     float& b, float& fb, int& steps);
  // Fast approx only: step 3 for n brackets at once (one evaluator call per Newton iteration
  // for all of them), as docs/ray_methods.md with the sign roles swapped when seekExit; t[i]
  // the refined hits (a == b: t = a).
  void refineMany(int n, const Vec3* o, const Vec3* d, const float* a, const float* fa,
                  const float* b, const float* fb, bool seekExit, float* t);
  // Model colour s[1..3] at n points (0 where the model sets none).
  void colors(const float* xs, const float* ys, const float* zs, float* r, float* g, float* b,
              int n);
  // docs/ray_methods.md, "Float overflow": fast approx samples with no finite float value
  // take the sign of their double value (ApproxKernel::setDoubleResample).
  void setDoubleResample(bool on) { resample_ = on; }
  SearchStats& stats() { return stats_; }
  Method method() const { return method_; }
  bool reference() const { return reference_; }

 private:
  SearchHit findApproxFloat(Vec3 o, Vec3 d, float t0, float t1, bool seekExit);
  SearchHit findApproxDouble(Vec3 o, Vec3 d, float t0, float t1, bool seekExit);
  SearchHit findInterval(Vec3 o, Vec3 d, float t0, float t1, bool seekExit);
  double pointValue(const DVec3& p) const;
  bool doubleNormal(int i, const float* px, const float* py, const float* pz, float* nx, float* ny,
                    float* nz) const;
  void noteLoopCap();

  int aDim_, sDim_;
  Method method_ = Method::Approx;  // never Auto
  bool reference_ = false;
  MethodParams mp_;
  std::vector<double> params_;
  const hfc::AnalyticModel* model_ = nullptr;
  std::unique_ptr<hfc::AnalyticPacket> packet_;  // fast analytic: model_'s packet routine
  hfc::BatchEvaluator batch_;
  hfc::PointEvaluator point_;  // f: the value program (hfc/eval/value_program.h)
  hfc::GradientEvaluator grad_;
  hfc::PointEvaluator attrs_;  // reference colours: the full program
  hfc::IntervalEvaluator interval_;
  std::vector<float> bx_, by_, bz_, bf_, bgx_, bgy_, bgz_, battrs_;
  std::vector<float*> attrPtrs_;
  std::vector<double> pattrs_;
  hfc::DoubleResampler resampler_;
  bool resample_ = false;
  SearchStats stats_;
};

}  // namespace frep::cpu
