// The double-precision reference search (see reference_kernel.h), one lane at a time.
#include "cpu/reference_kernel.h"

#include <algorithm>
#include <cmath>

namespace frep::cpu {

ReferenceKernel::ReferenceKernel(const hfc::Program& program)
    : aDim_(program.aDim), point_(program), grad_(program) {
  prepare(MethodParams{}, {});
}

void ReferenceKernel::prepare(const MethodParams& method, const std::vector<double>& params) {
  method_ = method;
  params_.assign(std::max(aDim_, 1), 0.0);
  for (size_t i = 0; i < params_.size() && i < params.size(); ++i) params_[i] = params[i];
}

double ReferenceKernel::f(const double* o, const double* d, double t) const {
  const double p[3] = {o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]};
  hfc::PointResult r = point_.eval(p, params_);
  return r.status == hfc::EvalStatus::Ok ? r.value : NAN;
}

void ReferenceKernel::gradAt(const double* o, const double* d, double t, double& value,
                             double* grad) const {
  const double p[3] = {o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]};
  hfc::GradientResult r = grad_.eval(p, params_);
  const bool ok = r.status == hfc::EvalStatus::Ok;
  value = ok ? r.value : NAN;
  for (int k = 0; k < 3; ++k) grad[k] = ok ? r.grad[k] : NAN;
}

void ReferenceKernel::intersectOne(RayBatch& rays, int i) {
  const double o[3] = {rays.ox[i], rays.oy[i], rays.oz[i]};
  const double d[3] = {rays.dx[i], rays.dy[i], rays.dz[i]};
  const double t0 = rays.t0[i], t1 = rays.t1[i];
  const double step = static_cast<double>(method_.step) / kReferenceStepDivisor;
  const long maxSteps = static_cast<long>(method_.maxSteps) * kReferenceStepDivisor;
  rays.hit[i] = false;
  rays.t[i] = INFINITY;
  rays.nx[i] = rays.ny[i] = rays.nz[i] = 0.0f;

  double t = t0, a = t0, b = t0, fa = f(o, d, t0), fb = fa;
  bool bracketed = false;  // false: hit at t0, nothing to refine
  if (fa >= 0.0) {
    rays.steps[i] = 1;
  } else {
    for (long k = 1;; ++k) {
      const double tk = std::min(t0 + static_cast<double>(k) * step, t1);
      const double fk = f(o, d, tk);
      rays.steps[i] = static_cast<int>(std::min<long>(k, 1L << 30));
      if (fk >= 0.0) {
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
  double g, grad[3];
  gradAt(o, d, t, g, grad);
  if (bracketed) {
    const double tol = kReferenceTolerance;
    const int iters = static_cast<int>(std::clamp(std::ceil(std::log2((b - a) / tol)), 1.0, 50.0));
    for (int it = 0; it < iters; ++it) {
      const double gp = grad[0] * d[0] + grad[1] * d[1] + grad[2] * d[2];
      // Unlike the fast paths (docs/ray_methods.md), a Newton step shorter than a thousandth
      // of the tolerance ends the search: past convergence the candidate is no longer
      // strictly inside the bracket and the safeguard would bisect t away from the root.
      if (g == 0.0 || (gp != 0.0 && std::fabs(g / gp) < 1e-3 * tol)) {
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
      if (g >= 0.0)
        b = t, fb = g;
      else
        a = t, fa = g;
      if (b - a < tol) break;
    }
  }
  Vec3 n{0, 0, 0};
  if (method_.normals == NormalMode::CentralDifference) {
    const double h = 1e-3, p[3] = {o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]};
    for (int k = 0; k < 3; ++k) {
      double q[3] = {p[0], p[1], p[2]};
      q[k] = p[k] + h;
      hfc::PointResult hi = point_.eval(q, params_);
      q[k] = p[k] - h;
      hfc::PointResult lo = point_.eval(q, params_);
      grad[k] = (hi.value - lo.value) / (2 * h);
    }
  }
  const double len = std::sqrt(grad[0] * grad[0] + grad[1] * grad[1] + grad[2] * grad[2]);
  if (len > 0 && std::isfinite(len))
    n = {static_cast<float>(-grad[0] / len), static_cast<float>(-grad[1] / len),
         static_cast<float>(-grad[2] / len)};
  else
    n = {-rays.dx[i], -rays.dy[i], -rays.dz[i]};
  rays.hit[i] = true;
  rays.t[i] = static_cast<float>(t);
  rays.nx[i] = n[0], rays.ny[i] = n[1], rays.nz[i] = n[2];
}

void ReferenceKernel::intersect(RayBatch& rays) {
  for (int i = 0; i < rays.n; ++i) intersectOne(rays, i);
}

void ReferenceKernel::colors(const float* xs, const float* ys, const float* zs, float* r,
                             float* g, float* b, int n) {
  for (int i = 0; i < n; ++i) {
    const double p[3] = {xs[i], ys[i], zs[i]};
    hfc::PointResult res = point_.eval(p, params_);
    auto at = [&](size_t k) { return k < res.attrs.size() ? static_cast<float>(res.attrs[k]) : 0.f; };
    r[i] = at(0), g[i] = at(1), b[i] = at(2);
  }
}

}  // namespace frep::cpu
