// The double-precision reference search (see reference_kernel.h), one lane at a time.
#include "cpu/reference_kernel.h"

#include <algorithm>
#include <cmath>

#include "hfc/eval/value_program.h"
#include "render/constants.h"

namespace frep::cpu {

ReferenceKernel::ReferenceKernel(const hfc::Program& program)
    : aDim_(program.aDim),
      point_(hfc::valueProgram(program)),
      grad_(hfc::valueProgram(program)),
      attrs_(program) {
  prepare(MethodParams{}, {});
}

void ReferenceKernel::prepare(const MethodParams& method, const std::vector<double>& params) {
  method_ = method;
  params_.assign(std::max(aDim_, 1), 0.0);
  for (size_t i = 0; i < params_.size() && i < params.size(); ++i) params_[i] = params[i];
}

double ReferenceKernel::f(const DVec3& o, const DVec3& d, double t) const {
  // allocation-free: no message text (a domain error on half of space is common)
  double v = 0;
  const hfc::EvalStatus s = point_.evalInto(coords(o + t * d), params_, v, {});
  if (s == hfc::EvalStatus::LoopCap) capped_ = true;
  return s == hfc::EvalStatus::Ok ? v : NAN;
}

void ReferenceKernel::gradAt(const DVec3& o, const DVec3& d, double t, double& value,
                             DVec3& grad) const {
  hfc::GradientResult r = grad_.eval(coords(o + t * d), params_);
  const bool ok = r.status == hfc::EvalStatus::Ok;
  value = ok ? r.value : NAN;
  for (int k = 0; k < 3; ++k) grad[k] = ok ? r.grad[k] : NAN;
}

void ReferenceKernel::intersectOne(RayBatch& rays, int i) {
  const DVec3 o(rays.ox[i], rays.oy[i], rays.oz[i]);
  const DVec3 d(rays.dx[i], rays.dy[i], rays.dz[i]);
  const double t0 = rays.t0[i], t1 = rays.t1[i];
  const double step = static_cast<double>(method_.step) / kReferenceStepDivisor;
  const long maxSteps = static_cast<long>(method_.maxSteps) * kReferenceStepDivisor;
  rays.hit[i] = false;
  rays.t[i] = INFINITY;
  rays.nx[i] = rays.ny[i] = rays.nz[i] = 0.0f;

  // docs/ray_methods.md, "Loop caps": a sample stopped at a loop cap ends the ray, a miss
  capped_ = false;
  double t = t0, a = t0, b = t0, fa = f(o, d, t0), fb = fa;
  bool bracketed = false;  // false: hit at t0, nothing to refine
  auto endCapped = [&](long k) {
    rays.steps[i] = static_cast<int>(std::min<long>(std::max(k, 1L), 1L << 30));
    ++stats_.loopCapHits;
  };
  if (capped_) return endCapped(0);
  if (fa > 0.0) {
    rays.steps[i] = 1;
  } else {
    for (long k = 1;; ++k) {
      const double tk = std::min(t0 + static_cast<double>(k) * step, t1);
      const double fk = f(o, d, tk);
      if (capped_) return endCapped(k);
      rays.steps[i] = static_cast<int>(std::min<long>(k, 1L << 30));
      if (fk > 0.0) {
        b = tk, fb = fk, bracketed = true;
        break;
      }
      if (tk == t1) return;
      if (k >= maxSteps) {
        ++stats_.maxStepMisses;
        return;
      }
      a = tk, fa = fk;
    }
    t = b;
  }
  double g;
  DVec3 grad;
  gradAt(o, d, t, g, grad);
  if (bracketed) {
    const double tol = kReferenceTolerance;
    const int iters = static_cast<int>(
        std::clamp(std::ceil(std::log2((b - a) / tol)), 1.0, double(kNewtonMaxIterations)));
    for (int it = 0; it < iters; ++it) {
      const double gp = glm::dot(grad, d);
      // Unlike the fast paths (docs/ray_methods.md), a Newton step shorter than a thousandth
      // of the tolerance ends the search: past convergence the candidate is no longer
      // strictly inside the bracket and the safeguard would bisect t away from the root.
      if (g == 0.0 || (gp != 0.0 && std::fabs(g / gp) < kReferenceConverged * tol)) {
        if (g != 0.0) t -= g / gp;
        gradAt(o, d, t, g, grad);
        break;
      }
      double c = t - g / gp;
      if (gp == 0.0 || !(c > a && c < b)) {
        c = a - fa * (b - a) / (fb - fa);
        if (!(c > a && c < b)) c = 0.5 * (a + b);
      }
      t = c;
      gradAt(o, d, t, g, grad);
      if (g > 0.0)
        b = t, fb = g;
      else
        a = t, fa = g;
      if (b - a < tol) break;
    }
  }
  Vec3 n{0, 0, 0};
  if (method_.normals == NormalMode::CentralDifference) {
    const double h = kCentralStepDouble;
    const DVec3 p = o + t * d;
    for (int k = 0; k < 3; ++k) {
      DVec3 q = p;
      q[k] = p[k] + h;
      hfc::PointResult hi = point_.eval(coords(q), params_);
      q[k] = p[k] - h;
      hfc::PointResult lo = point_.eval(coords(q), params_);
      grad[k] = (hi.value - lo.value) / (2 * h);
    }
  }
  const double len = glm::length(grad);
  if (len > 0 && std::isfinite(len))
    n = Vec3(-grad / len);
  else
    n = {-rays.dx[i], -rays.dy[i], -rays.dz[i]};
  rays.hit[i] = true;
  rays.t[i] = static_cast<float>(t);
  rays.nx[i] = n[0], rays.ny[i] = n[1], rays.nz[i] = n[2];
}

void ReferenceKernel::intersect(RayBatch& rays) {
  for (int i = 0; i < rays.n; ++i) intersectOne(rays, i);
}

void ReferenceKernel::colors(const float* xs, const float* ys, const float* zs, float* r, float* g,
                             float* b, int n) {
  for (int i = 0; i < n; ++i) {
    // An attribute with no value (a domain error in s[]'s computation) is a NaN colour,
    // counted as on the float paths; f had a value there (the value program's).
    hfc::PointResult res = attrs_.eval(coords(DVec3(xs[i], ys[i], zs[i])), params_);
    const bool ok = res.status == hfc::EvalStatus::Ok;
    auto at = [&](size_t k) {
      if (!ok) return NAN;
      return k < res.attrs.size() ? static_cast<float>(res.attrs[k]) : 0.f;
    };
    r[i] = at(0), g[i] = at(1), b[i] = at(2);
  }
}

}  // namespace frep::cpu
