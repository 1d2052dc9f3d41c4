// The single-ray search of every method in both directions (see ray_search.h). The approx
// search is docs/ray_methods.md steps 1-3 on h = sgn f (sgn = -1 for the exit search, where
// "found" means f < 0 or no value).
#include "cpu/ray_search.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "cpu/reference_kernel.h"
#include "hfc/eval/interval_math.h"
#include "hfc/eval/value_program.h"
#include "hfc/methods/interval_ray.h"
#include "render/camera.h"
#include "render/constants.h"

namespace frep::cpu {

namespace {
constexpr int kChunk = 64;  // sign-search points per batch evaluator call

// Whether f at a sign-search point ends the search: inside (f > 0) for an entry, outside
// (f <= 0 or no value) for an exit.
template <typename T>
inline bool found(T f, bool seekExit) {
  return seekExit ? !(f > 0) : (f > 0);
}

// Step 3 of the approximate method on the bracket [a, b] (found(f(b)), !found(f(a))):
// safeguarded Newton on h = sgn f. vg(t, f, fp) gives f and dot(grad f, d) at t. Fast mode as
// docs/ray_methods.md (from the near end a, converged when a Newton step is below tol/16, as
// ApproxKernel); reference mode as ReferenceKernel (from b, converged below tol/1000).
template <typename T, class VG>
T refineBracket(T a, T b, T fa, T fb, T tol, bool seekExit, bool reference, VG vg) {
  const T sgn = seekExit ? T(-1) : T(1);
  T ha = sgn * fa, hb = sgn * fb;
  T t = reference ? b : a, f, fp;
  vg(t, f, fp);
  const int iters =
      static_cast<int>(std::clamp<T>(std::ceil(std::log2((b - a) / tol)), 1, kNewtonMaxIterations));
  for (int it = 0; it < iters; ++it) {
    const T g = sgn * f, gp = sgn * fp;
    if (reference && (g == 0 || (gp != 0 && std::fabs(g / gp) < T(kReferenceConverged) * tol))) {
      if (g != 0) t -= g / gp;
      break;  // converged (as ReferenceKernel)
    }
    T c = t - g / gp;
    if (!reference && gp != 0 && std::fabs(g / gp) < tol * T(kNewtonConverged) && c >= a && c <= b)
      return c;
    if (gp == 0 || !(c > a && c < b)) {
      c = a - ha * (b - a) / (hb - ha);
      if (!(c > a && c < b)) c = T(0.5) * (a + b);
    }
    t = c;
    vg(t, f, fp);
    if (found(f, seekExit))
      b = t, hb = sgn * f;
    else
      a = t, ha = sgn * f;
    if (b - a < tol) break;
  }
  return t;
}
}  // namespace

RaySearch::RaySearch(const hfc::Program& program)
    : aDim_(program.aDim),
      sDim_(program.sDim),
      batch_(program),
      point_(hfc::valueProgram(program)),
      grad_(hfc::valueProgram(program)),
      attrs_(program),
      interval_(program),
      resampler_(program) {
  for (auto* v : {&bx_, &by_, &bz_, &bf_, &bgx_, &bgy_, &bgz_}) v->resize(6 * kChunk);
  battrs_.resize(static_cast<size_t>(std::max(sDim_, 1)) * 6 * kChunk);
  for (int k = 0; k < sDim_; ++k)
    attrPtrs_.push_back(&battrs_[static_cast<size_t>(k) * 6 * kChunk]);
  pattrs_.resize(std::max(sDim_, 1));
  prepare(Method::Approx, false, MethodParams{}, {}, nullptr);
}

void RaySearch::prepare(Method method, bool reference, const MethodParams& mp,
                        const std::vector<double>& params, const hfc::AnalyticModel* model) {
  assert(method != Method::Auto && "resolve Auto (resolveMethod) before preparing a search");
  method_ = method;
  reference_ = reference;
  mp_ = mp;
  model_ = model;
  packet_.reset();
  if (method == Method::Analytic && !reference && model)
    packet_ = std::make_unique<hfc::AnalyticPacket>(*model);
  params_.assign(std::max(aDim_, 1), 0.0);
  for (size_t i = 0; i < params_.size() && i < params.size(); ++i) params_[i] = params[i];
  std::vector<float> pf(params_.begin(), params_.end());
  batch_.setParams(pf);
  resampler_.setParams(params_);
}

void RaySearch::noteLoopCap() {
  if (batch_.loopCapHit()) {
    ++stats_.loopCapHits;
    batch_.resetLoopCap();
  }
}

double RaySearch::pointValue(const DVec3& p) const {
  double v;
  hfc::EvalStatus st = point_.evalInto(coords(p), params_, v, {});
  return st == hfc::EvalStatus::Ok ? v : NAN;
}

SearchHit RaySearch::find(Vec3 o, Vec3 d, float t0, float t1, bool seekExit, bool withNormal) {
  SearchHit h;
  switch (method_) {
    case Method::Approx:
      h = reference_ ? findApproxDouble(o, d, t0, t1, seekExit)
                     : findApproxFloat(o, d, t0, t1, seekExit);
      break;
    case Method::Analytic: {
      if (!model_) return h;
      hfc::AnalyticHit a;
      if (reference_) {
        const DVec3 od(o), dd(d);
        a = hfc::analyticIntersect<double>(*model_, glm::value_ptr(od), glm::value_ptr(dd), t0, t1,
                                           seekExit);
      } else {
        a = hfc::analyticIntersect<float>(*model_, glm::value_ptr(o), glm::value_ptr(d), t0, t1,
                                          seekExit);
      }
      h.hit = a.hit;
      h.t = a.hit ? static_cast<float>(a.t) : INFINITY;
      h.steps = a.roots;
      break;
    }
    case Method::Interval: h = findInterval(o, d, t0, t1, seekExit); break;
    case Method::Auto:  // resolved before prepare(): no search
      break;
  }
  if (h.hit && withNormal) h.n = normalAt(o + d * h.t, d);
  return h;
}

void RaySearch::findMany(int n, const float* ox, const float* oy, const float* oz, const float* dx,
                         const float* dy, const float* dz, const float* t0, const float* t1,
                         bool seekExit, bool* hit, float* t, int* steps) {
  if (!packet_) {
    for (int i = 0; i < n; ++i) {
      const SearchHit h =
          find({ox[i], oy[i], oz[i]}, {dx[i], dy[i], dz[i]}, t0[i], t1[i], seekExit, false);
      hit[i] = h.hit, t[i] = h.t, steps[i] = h.steps;
    }
    return;
  }
  constexpr int kLanes = hfc::AnalyticPacket::kLanes;
  for (int b = 0; b < n; b += kLanes) {
    const hfc::AnalyticPacket::Rays rays{
        std::min(kLanes, n - b), ox + b, oy + b, oz + b, dx + b, dy + b, dz + b, t0 + b, t1 + b};
    packet_->intersect(rays, seekExit, hit + b, t + b, steps + b);
    for (int j = 0; j < rays.n; ++j)
      if (!hit[b + j]) t[b + j] = INFINITY;
  }
}

SearchHit RaySearch::findApproxFloat(Vec3 o, Vec3 d, float t0, float t1, bool seekExit) {
  SearchHit h;
  float a, fa, b, fb;
  if (!approxBracket(o, d, t0, t1, seekExit, a, fa, b, fb, h.steps)) return h;
  h.hit = true;
  if (a == b) {
    h.t = t0;
    return h;
  }
  auto vg = [&](float t, float& f, float& fp) {
    bx_[0] = o[0] + t * d[0], by_[0] = o[1] + t * d[1], bz_[0] = o[2] + t * d[2];
    batch_.evalGrad(bx_.data(), by_.data(), bz_.data(), bf_.data(), bgx_.data(), bgy_.data(),
                    bgz_.data(), 1);
    noteLoopCap();
    if (resample_) resampler_.resample(bx_.data(), by_.data(), bz_.data(), bf_.data(), 1);
    f = bf_[0];
    fp = bgx_[0] * d[0] + bgy_[0] * d[1] + bgz_[0] * d[2];
  };
  if (resample_ && (hfc::DoubleResampler::fromDouble(fa) || hfc::DoubleResampler::fromDouble(fb))) {
    // docs/ray_methods.md, "Float overflow": bisection on the samples' signs
    const float tol = mp_.tolerance;
    const int iters = static_cast<int>(
        std::clamp<float>(std::ceil(std::log2((b - a) / tol)), 1, kNewtonMaxIterations));
    float f, fp;
    for (int it = 0; it < iters; ++it) {
      const float t = 0.5f * (a + b);
      vg(t, f, fp);
      if (found(f, seekExit))
        b = t;
      else
        a = t;
      if (b - a < tol) break;
    }
    h.t = b;  // the found end, as the GPU
    return h;
  }
  h.t = refineBracket<float>(a, b, fa, fb, mp_.tolerance, seekExit, false, vg);
  return h;
}

bool RaySearch::approxBracket(Vec3 o, Vec3 d, float t0, float t1, bool seekExit, float& a,
                              float& fa, float& b, float& fb, int& steps) {
  steps = 0;
  const float step = mp_.step;
  const long maxSteps = std::max(mp_.maxSteps, 1);
  auto evalTs = [&](const float* ts, int n) {
    for (int j = 0; j < n; ++j) {
      bx_[j] = o[0] + ts[j] * d[0];
      by_[j] = o[1] + ts[j] * d[1];
      bz_[j] = o[2] + ts[j] * d[2];
    }
    batch_.eval(bx_.data(), by_.data(), bz_.data(), bf_.data(), n);
    noteLoopCap();
    if (resample_) resampler_.resample(bx_.data(), by_.data(), bz_.data(), bf_.data(), n);
  };
  float ts[kChunk];
  ts[0] = t0;
  evalTs(ts, 1);
  float fPrev = bf_[0], tPrev = t0;
  if (found(fPrev, seekExit)) {
    a = b = t0, fa = fb = fPrev, steps = 1;
    return true;
  }
  bool bracketed = false;
  for (long k0 = 1; !bracketed;) {
    int c = 0;
    for (; c < kChunk; ++c) {
      const long k = k0 + c;
      ts[c] = std::min(t0 + static_cast<float>(k) * step, t1);
      if (ts[c] == t1 || k >= maxSteps) {
        ++c;
        break;
      }
    }
    evalTs(ts, c);
    for (int j = 0; j < c; ++j) {
      const long k = k0 + j;
      steps = static_cast<int>(std::min<long>(k, 1L << 30));
      if (found(bf_[j], seekExit)) {
        a = tPrev, fa = fPrev, b = ts[j], fb = bf_[j], bracketed = true;
        break;
      }
      if (ts[j] == t1) return false;
      if (k >= maxSteps) {
        ++stats_.maxStepMisses;
        return false;
      }
      tPrev = ts[j], fPrev = bf_[j];
    }
    k0 += c;
  }
  return true;
}

SearchHit RaySearch::findApproxDouble(Vec3 o3, Vec3 d3, float t0f, float t1f, bool seekExit) {
  SearchHit h;
  const DVec3 o(o3), d(d3);
  const double t0 = t0f, t1 = t1f;
  const double step = static_cast<double>(mp_.step) / kReferenceStepDivisor;
  const long maxSteps = static_cast<long>(std::max(mp_.maxSteps, 1)) * kReferenceStepDivisor;
  auto f = [&](double t) { return pointValue(o + t * d); };
  double a = t0, fa = f(t0), b = t0, fb = fa;
  if (found(fa, seekExit)) {
    h.hit = true, h.t = t0f, h.steps = 1;
    return h;
  }
  for (long k = 1;; ++k) {
    const double tk = std::min(t0 + static_cast<double>(k) * step, t1);
    const double fk = f(tk);
    h.steps = static_cast<int>(std::min<long>(k, 1L << 30));
    if (found(fk, seekExit)) {
      b = tk, fb = fk;
      break;
    }
    if (tk == t1) return h;
    if (k >= maxSteps) {
      ++stats_.maxStepMisses;
      return h;
    }
    a = tk, fa = fk;
  }
  auto vg = [&](double t, double& v, double& vp) {
    hfc::GradientResult r = grad_.eval(coords(o + t * d), params_);
    const bool ok = r.status == hfc::EvalStatus::Ok;
    v = ok ? r.value : NAN;
    vp = ok ? r.grad[0] * d[0] + r.grad[1] * d[1] + r.grad[2] * d[2] : NAN;
  };
  h.hit = true;
  h.t = static_cast<float>(
      refineBracket<double>(a, b, fa, fb, kReferenceTolerance, seekExit, true, vg));
  return h;
}

SearchHit RaySearch::findInterval(Vec3 o3, Vec3 d3, float t0, float t1, bool seekExit) {
  SearchHit h;
  const DVec3 o(o3), d(d3);
  auto encl = [&](double ta, double tb, double& lo, double& hi) {
    hfc::iv::takeOverflow();
    hfc::Interval r =
        interval_.evalSegment(glm::value_ptr(o), glm::value_ptr(d), hfc::Interval{ta, tb}, params_);
    if (r.empty()) {
      lo = hi = -INFINITY;  // no value anywhere on the segment: outside
    } else {
      lo = r.lo, hi = r.hi;
    }
    return hfc::iv::takeOverflow();  // searched on point values (hfc/methods/interval_ray.h)
  };
  // A point value that stops at a loop cap ends the ray as a miss (docs/ray_methods.md).
  bool capped = false;
  auto value = [&](double t) {
    double v;
    const DVec3 p = o + t * d;
    capped = point_.evalInto(coords(p), params_, v, {}) == hfc::EvalStatus::LoopCap;
    return v;
  };
  hfc::IntervalRayOptions opt;
  opt.tolerance = reference_ ? kReferenceTolerance : static_cast<double>(mp_.tolerance);
  opt.stackDepth = mp_.intervalStack;
  opt.fallbackStep = mp_.step;
  opt.seekExit = seekExit;
  opt.maxPops = hfc::intervalMaxPops(mp_.maxSteps);  // the GPU's cap too
  hfc::IntervalRayHit r = hfc::intervalIntersect(
      encl, value, [&] { return capped; }, t0, t1, opt);
  if (r.stackFull || r.popCapped) ++stats_.stackOverflows;
  if (r.loopCapped) ++stats_.loopCapHits;
  h.hit = r.hit;
  h.t = r.hit ? static_cast<float>(r.t) : INFINITY;
  h.steps = r.pops;
  return h;
}

void RaySearch::refineMany(int n, const Vec3* o, const Vec3* d, const float* a0, const float* fa0,
                           const float* b0, const float* fb0, bool seekExit, float* t) {
  const float tol = mp_.tolerance, sgn = seekExit ? -1.0f : 1.0f;
  // Up to 6 kChunk entries per slice (the size of the evaluator buffers): one evaluator call
  // per Newton iteration for the whole slice, so the calls stay full as entries converge.
  constexpr int kSlice = 6 * kChunk;
  for (int base = 0; base < n; base += kSlice) {
    const int m = std::min(kSlice, n - base);
    float A[kSlice], B[kSlice], HA[kSlice], HB[kSlice], T[kSlice];
    int iters[kSlice], live[kSlice], nLive = 0;
    bool bisect[kSlice];  // docs/ray_methods.md, "Float overflow": an end's sign from double
    for (int q = 0; q < m; ++q) {
      const int i = base + q;
      A[q] = a0[i], B[q] = b0[i], HA[q] = sgn * fa0[i], HB[q] = sgn * fb0[i], T[q] = A[q];
      bisect[q] = resample_ && (hfc::DoubleResampler::fromDouble(fa0[i]) ||
                                hfc::DoubleResampler::fromDouble(fb0[i]));
      if (A[q] == B[q]) continue;  // found at t0
      const float r = std::ceil(std::log2((B[q] - A[q]) / tol));
      iters[q] = r >= 1.0f ? static_cast<int>(std::min(r, float(kNewtonMaxIterations))) : 1;
      live[nLive++] = q;
    }
    float G[kSlice], GP[kSlice];
    auto evalAt = [&](const int* which, int k) {
      for (int j = 0; j < k; ++j) {
        const int q = which[j], i = base + q;
        bx_[j] = o[i][0] + T[q] * d[i][0];
        by_[j] = o[i][1] + T[q] * d[i][1];
        bz_[j] = o[i][2] + T[q] * d[i][2];
      }
      batch_.evalGrad(bx_.data(), by_.data(), bz_.data(), bf_.data(), bgx_.data(), bgy_.data(),
                      bgz_.data(), k);
      noteLoopCap();
      if (resample_) resampler_.resample(bx_.data(), by_.data(), bz_.data(), bf_.data(), k);
      for (int j = 0; j < k; ++j) {
        const int q = which[j], i = base + q;
        G[q] = sgn * bf_[j];
        GP[q] = sgn * (bgx_[j] * d[i][0] + bgy_[j] * d[i][1] + bgz_[j] * d[i][2]);
      }
    };
    if (nLive > 0) evalAt(live, nLive);
    for (int it = 0; nLive > 0; ++it) {
      int still = 0;
      int evalList[kSlice], nEval = 0;
      for (int j = 0; j < nLive; ++j) {
        const int q = live[j];
        if (bisect[q]) {
          T[q] = 0.5f * (A[q] + B[q]);
          evalList[nEval++] = q;
          continue;
        }
        const float step = G[q] / GP[q];
        float c = T[q] - step;
        if (GP[q] != 0.0f && std::fabs(step) < tol * kNewtonConverged && c >= A[q] && c <= B[q]) {
          T[q] = c;  // converged
          continue;
        }
        if (GP[q] == 0.0f || !(c > A[q] && c < B[q])) {
          c = A[q] - HA[q] * (B[q] - A[q]) / (HB[q] - HA[q]);
          if (!(c > A[q] && c < B[q])) c = 0.5f * (A[q] + B[q]);
        }
        T[q] = c;
        evalList[nEval++] = q;
      }
      if (nEval > 0) evalAt(evalList, nEval);
      for (int j = 0; j < nEval; ++j) {
        const int q = evalList[j];
        const float f = sgn * G[q];  // G holds h = sgn f
        if (found(f, seekExit))
          B[q] = T[q], HB[q] = G[q];
        else
          A[q] = T[q], HA[q] = G[q];
        if (it + 1 < iters[q] && !(B[q] - A[q] < tol)) live[still++] = q;
      }
      nLive = still;
    }
    // a bisected bracket's hit is its found end, as the GPU
    for (int q = 0; q < m; ++q) t[base + q] = bisect[q] && A[q] != B[q] ? B[q] : T[q];
  }
}

Vec3 RaySearch::normalAt(Vec3 p, Vec3 d) {
  float nx, ny, nz;
  normals(1, &p[0], &p[1], &p[2], &d[0], &d[1], &d[2], &nx, &ny, &nz);
  return {nx, ny, nz};
}

// docs/ray_methods.md, "Float overflow": the normal from the double gradient where the float
// one is not finite; false where double has none either.
bool RaySearch::doubleNormal(int i, const float* px, const float* py, const float* pz, float* nx,
                             float* ny, float* nz) const {
  float n[3];
  if (!resampler_.normalAt(px[i], py[i], pz[i], n)) return false;
  nx[i] = n[0], ny[i] = n[1], nz[i] = n[2];
  return true;
}

void RaySearch::normals(int n, const float* px, const float* py, const float* pz, const float* dx,
                        const float* dy, const float* dz, float* nx, float* ny, float* nz) {
  const bool central = mp_.normals == NormalMode::CentralDifference;
  auto finish = [&](int i, double gx, double gy, double gz) {
    const double len = std::sqrt(gx * gx + gy * gy + gz * gz);
    if (len > 0 && std::isfinite(len)) {
      nx[i] = static_cast<float>(-gx / len), ny[i] = static_cast<float>(-gy / len);
      nz[i] = static_cast<float>(-gz / len);
    } else {
      nx[i] = -dx[i], ny[i] = -dy[i], nz[i] = -dz[i];  // no gradient: face the ray
    }
  };
  if (reference_) {
    for (int i = 0; i < n; ++i) {
      const DVec3 p(px[i], py[i], pz[i]);
      double g[3];
      if (central) {
        for (int k = 0; k < 3; ++k) {
          DVec3 q = p;
          q[k] = p[k] + kCentralStepDouble;
          const double hi = pointValue(q);
          q[k] = p[k] - kCentralStepDouble;
          g[k] = (hi - pointValue(q)) / (2 * kCentralStepDouble);
        }
      } else {
        hfc::GradientResult r = grad_.eval(coords(p), params_);
        for (int k = 0; k < 3; ++k) g[k] = r.status == hfc::EvalStatus::Ok ? r.grad[k] : NAN;
      }
      finish(i, g[0], g[1], g[2]);
    }
    return;
  }
  // central differences take 6 points per normal; the gradient one (slices of 6 kChunk)
  const int slice = central ? kChunk : 6 * kChunk;
  for (int base = 0; base < n; base += slice) {
    const int m = std::min(slice, n - base);
    if (central) {
      for (int q = 0; q < m; ++q)
        for (int k = 0; k < 6; ++k) {
          const float h = (k & 1) ? -kCentralStep : kCentralStep;
          bx_[6 * q + k] = px[base + q] + (k / 2 == 0 ? h : 0.0f);
          by_[6 * q + k] = py[base + q] + (k / 2 == 1 ? h : 0.0f);
          bz_[6 * q + k] = pz[base + q] + (k / 2 == 2 ? h : 0.0f);
        }
      batch_.eval(bx_.data(), by_.data(), bz_.data(), bf_.data(), 6 * m);
      noteLoopCap();
      for (int q = 0; q < m; ++q) {
        const float* v = &bf_[6 * q];
        if (resample_ && !std::isfinite(v[0] + v[1] + v[2] + v[3] + v[4] + v[5]) &&
            doubleNormal(base + q, px, py, pz, nx, ny, nz))
          continue;
        finish(base + q, (v[0] - v[1]) / (2 * kCentralStep), (v[2] - v[3]) / (2 * kCentralStep),
               (v[4] - v[5]) / (2 * kCentralStep));
      }
    } else {
      batch_.evalGrad(px + base, py + base, pz + base, bf_.data(), bgx_.data(), bgy_.data(),
                      bgz_.data(), m);
      noteLoopCap();
      for (int q = 0; q < m; ++q) {
        if (resample_ && !std::isfinite(bgx_[q] + bgy_[q] + bgz_[q]) &&
            doubleNormal(base + q, px, py, pz, nx, ny, nz))
          continue;
        finish(base + q, bgx_[q], bgy_[q], bgz_[q]);
      }
    }
  }
}

void RaySearch::colors(const float* xs, const float* ys, const float* zs, float* r, float* g,
                       float* b, int n) {
  const int sd = sDim_;
  if (reference_) {
    for (int i = 0; i < n; ++i) {
      const DVec3 p(xs[i], ys[i], zs[i]);
      double v;
      std::fill(pattrs_.begin(), pattrs_.end(), 0.0);
      // an attribute with no value is a NaN colour (counted), f having one there
      if (attrs_.evalInto(coords(p), params_, v, pattrs_) != hfc::EvalStatus::Ok)
        std::fill(pattrs_.begin(), pattrs_.end(), NAN);
      r[i] = sd > 0 ? static_cast<float>(pattrs_[0]) : 0.0f;
      g[i] = sd > 1 ? static_cast<float>(pattrs_[1]) : 0.0f;
      b[i] = sd > 2 ? static_cast<float>(pattrs_[2]) : 0.0f;
    }
    return;
  }
  for (int base = 0; base < n; base += kChunk) {
    const int m = std::min(kChunk, n - base);
    batch_.evalWithAttrs(xs + base, ys + base, zs + base, bf_.data(), attrPtrs_.data(), m);
    noteLoopCap();
    for (int j = 0; j < m; ++j) {
      r[base + j] = sd > 0 ? attrPtrs_[0][j] : 0.0f;
      g[base + j] = sd > 1 ? attrPtrs_[1][j] : 0.0f;
      b[base + j] = sd > 2 ? attrPtrs_[2][j] : 0.0f;
    }
  }
}

}  // namespace frep::cpu
