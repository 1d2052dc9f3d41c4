// Sign search and safeguarded Newton over a ray batch, on the float batch evaluator
// (docs/ray_methods.md is the specification; the GPU passes implement the same steps).
#include "cpu/approx_kernel.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "render/camera.h"
#include "render/constants.h"

namespace frep::cpu {

namespace {
// Sign-search chunking: each evaluator call covers kTargetPoints points (the batch
// evaluator runs whole chunks of 16..512 lanes, so a short call costs as much as a full one),
// split over the active lanes, at most kMaxChunk steps per lane. Steps past a lane's hit
// are wasted work but never change its answer.
constexpr int kTargetPoints = 256;
constexpr int kMinChunk = 4;
constexpr int kMaxChunk = 256;
constexpr int kCapacity = kMaxLanes * 64 > kTargetPoints ? kMaxLanes * 64 : kTargetPoints;
constexpr int kMaxRanges = 16;  // sample ranges per lane from the sign grid
}  // namespace

// Outside the anonymous namespace: ApproxKernel::Lane, which has external linkage, holds one.
enum class LaneState : unsigned char { Searching, Bracketed, HitAtStart, Miss };

struct ApproxKernel::Lane {
  LaneState state = LaneState::Searching;
  int k = -1;                          // last sign-search index evaluated
  float fPrev = 0;                     // f at t_k
  float a = 0, b = 0, fa = 0, fb = 0;  // bracket, f(a) < 0 <= f(b)
  // The sample ranges still to search, [ranges[2r], ranges[2r + 1]] for r in [range, nRanges):
  // [0, last] without a sign grid; with one, the samples it cannot prove to be outside.
  int range = 0, nRanges = 0;
  int ranges[2 * kMaxRanges];
};

ApproxKernel::ApproxKernel(const hfc::Program& program)
    : aDim_(program.aDim),
      sDim_(program.sDim),
      hasLoops_(std::any_of(program.code.begin(), program.code.end(),
                            [](const hfc::Instr& in) { return in.op == hfc::Op::Loop; })),
      eval_(program),
      interval_(program),
      resampler_(program) {
  fullOps_ = hfc::evaluationOps(program);
  for (auto* v : {&px_, &py_, &pz_, &f_, &gx_, &gy_, &gz_}) v->resize(kCapacity);
  attrs_.resize(static_cast<size_t>(std::max(sDim_, 1)) * kCapacity);
  for (int k = 0; k < sDim_; ++k) attrPtrs_.push_back(&attrs_[static_cast<size_t>(k) * kCapacity]);
  prepare(MethodParams{}, {});
}

void ApproxKernel::prepare(const MethodParams& method, const std::vector<double>& params) {
  method_ = method;
  std::vector<float> p(std::max(aDim_, 1), 0.0f);
  for (size_t i = 0; i < p.size() && i < params.size(); ++i) p[i] = static_cast<float>(params[i]);
  eval_.setParams(p);
  params_ = p;
  paramsDouble_.assign(p.size(), 0.0);
  for (size_t i = 0; i < p.size() && i < params.size(); ++i) paramsDouble_[i] = params[i];
  resampler_.setParams(params);
  if (cells_) cells_->setParams(p);
  if (refineCells_) refineCells_->setParams(p);
}

void ApproxKernel::setCellTapes(const hfc::CellTapes* search, const hfc::CellTapes* refine) {
  auto use = [&](const hfc::CellTapes* t, const hfc::CellTapes*& held,
                 std::unique_ptr<hfc::CellTapeEvaluator>& ev) {
    if (t == held) return;
    held = t;
    ev.reset();
    if (t) {
      ev = std::make_unique<hfc::CellTapeEvaluator>(*t);
      ev->setParams(params_);
    }
  };
  use(search, cellTapes_, cells_);
  use(refine, refineTapes_, refineCells_);
}

// The rays a loop cap ends are counted by the search (docs/ray_methods.md, "Loop caps").
void ApproxKernel::noteLoopCap() {
  if (eval_.loopCapHit()) eval_.resetLoopCap();
}

// The lanes the batch evaluator runs for n points when its chunk fits (16, 64, ..., 512).
static long paddedLanes(int n) {
  for (int c : {16, 64, 128, 256, 512})
    if (n <= c) return c;
  return (n + 511) / 512 * 512L;
}

void ApproxKernel::eval(int n) {
  stats_.points += n;
  stats_.paddedPoints += paddedLanes(n);
  ++stats_.calls;
  if (cells_) {
    const long before = cells_->ops(), instrBefore = cells_->instructions();
    cells_->eval(px_.data(), py_.data(), pz_.data(), f_.data(), n);
    stats_.ops += cells_->ops() - before;
    stats_.instructions += cells_->instructions() - instrBefore;
    if (cells_->loopCapHit()) cells_->resetLoopCap();  // counted per ray by the search
  } else {
    stats_.ops += static_cast<long>(n) * fullOps_;
    stats_.instructions += static_cast<long>(n) * eval_.valueInstructions();
    eval_.eval(px_.data(), py_.data(), pz_.data(), f_.data(), n);
    noteLoopCap();
  }
  if (resample_) resampler_.resample(px_.data(), py_.data(), pz_.data(), f_.data(), n);
}

void ApproxKernel::evalGrad(int n) {
  stats_.points += n;
  stats_.gradientPoints += n;
  stats_.paddedPoints += paddedLanes(n);
  ++stats_.calls;
  if (refineCells_) {
    hfc::CellTapeEvaluator& c = *refineCells_;
    const long before = c.ops(), gradBefore = c.gradientInstructions();
    c.evalGrad(px_.data(), py_.data(), pz_.data(), f_.data(), gx_.data(), gy_.data(), gz_.data(),
               n);
    stats_.ops += c.ops() - before;
    stats_.gradientInstructions += c.gradientInstructions() - gradBefore;
    stats_.instructions += c.gradientInstructions() - gradBefore;
    if (c.loopCapHit()) c.resetLoopCap();
  } else {
    stats_.ops += static_cast<long>(n) * fullOps_;
    stats_.gradientInstructions += static_cast<long>(n) * eval_.gradientInstructions();
    stats_.instructions += static_cast<long>(n) * eval_.gradientInstructions();
    eval_.evalGrad(px_.data(), py_.data(), pz_.data(), f_.data(), gx_.data(), gy_.data(),
                   gz_.data(), n);
    noteLoopCap();
  }
  if (resample_) resampler_.resample(px_.data(), py_.data(), pz_.data(), f_.data(), n);
}

void ApproxKernel::intersect(RayBatch& rays) {
  Lane lanes[kMaxLanes];
  for (int i = 0; i < rays.n; ++i) {
    rays.hit[i] = false;
    rays.t[i] = INFINITY;
    rays.nx[i] = rays.ny[i] = rays.nz[i] = 0.0f;
    rays.steps[i] = 0;
  }
  signSearch(rays, lanes);
  for (int i = 0; i < rays.n; ++i) stats_.searchSteps += rays.steps[i];
  if (rays.anyHit) {
    for (int i = 0; i < rays.n; ++i) {
      if (lanes[i].state == LaneState::Bracketed) rays.hit[i] = true, rays.t[i] = lanes[i].b;
      if (lanes[i].state == LaneState::HitAtStart) rays.hit[i] = true, rays.t[i] = rays.t0[i];
    }
    return;
  }
  refine(rays, lanes);
}

namespace {

// The sign-search points of one lane: p_j = o + t_j d, t_j = min(t0 + (k0 + j) step, t1).
// Cloned per ISA (the renderer itself is built for the baseline): this loop and the scan
// below are most of the bookkeeping per evaluated point.
__attribute__((target_clones("avx512f", "avx2", "default"))) void stepPoints(
    float t0, float t1, float step, int k0, int c, float ox, float oy, float oz, float dx, float dy,
    float dz, float* __restrict px, float* __restrict py, float* __restrict pz) {
  for (int j = 0; j < c; ++j) {
    const float t = std::min(t0 + static_cast<float>(k0 + j) * step, t1);
    px[j] = ox + t * dx;
    py[j] = oy + t * dy;
    pz[j] = oz + t * dz;
  }
}

// Index of the first f[j] > 0 (inside; 0 and NaN count as outside), or c; with `exit`, of
// the first f[j] that is not > 0.
__attribute__((target_clones("avx512f", "avx2", "default"))) int firstFound(const float* f, int c,
                                                                            bool exit) {
  for (int b = 0; b < c; b += 16) {
    const int e = std::min(16, c - b);
    unsigned mask = 0;
    for (int j = 0; j < e; ++j) mask |= static_cast<unsigned>((f[b + j] > 0.0f) != exit) << j;
    if (mask) return b + __builtin_ctz(mask);
  }
  return c;
}

// Index of the first sample whose evaluation stopped at a loop cap, or c.
int firstLoopCap(const float* f, int c) {
  for (int j = 0; j < c; ++j)
    if (hfc::isLoopCapNaN(f[j])) return j;
  return c;
}

}  // namespace

// Step 1 and 2 of the approximate method: f at t0, then t0 + k*step (clamped to t1) until
// f >= 0, t1 or maxSteps. t_k = min(t0 + k*step, t1) for every k, k = 0 included (t0 <= t1).
// Written as plain loops over each lane's block of points so the compiler vectorises them:
// the bookkeeping must cost less than the evaluation it feeds.
void ApproxKernel::signSearch(RayBatch& rays, Lane* lanes) {
  const float step = method_.step;
  const int maxSteps = std::max(method_.maxSteps, 1);
  int active[kMaxLanes], start[kMaxLanes], count[kMaxLanes], last[kMaxLanes];
  int nActive = 0;
  auto tAt = [&](int i, int k) {
    return std::min(rays.t0[i] + static_cast<float>(k) * step, rays.t1[i]);
  };
  auto miss = [&](int i) {
    lanes[i].state = LaneState::Miss;
    rays.steps[i] = std::max(last[i], 1);
    if (tAt(i, last[i]) != rays.t1[i]) ++stats_.maxStepMisses;
  };
  const float skipped = rays.seekExit ? FLT_MIN : -FLT_MIN;  // a proven, unevaluated sample
  for (int i = 0; i < rays.n; ++i) {
    // last[i]: the first k >= 1 with t_k == t1, capped at maxSteps.
    const float t0 = rays.t0[i], t1 = rays.t1[i];
    last[i] = hfc::lastSampleIndex(t0, t1, step, maxSteps);
    Lane& L = lanes[i];
    const float o[3] = {rays.ox[i], rays.oy[i], rays.oz[i]};
    const float d[3] = {rays.dx[i], rays.dy[i], rays.dz[i]};
    if (rays.haveSpans && rays.nSpans[i] >= 0) {
      L.nRanges = hfc::rangesFromSpans(rays.spans[i], rays.nSpans[i], t0, step, last[i], L.ranges,
                                       kMaxRanges);
    } else if (grid_) {
      L.nRanges = hfc::searchRanges(*grid_, o, d, t0, t1, step, last[i],
                                    rays.seekExit ? hfc::CellSign::Inside : hfc::CellSign::Outside,
                                    L.ranges, kMaxRanges);
    } else {
      L.nRanges = 1, L.ranges[0] = 0, L.ranges[1] = last[i];
    }
    if (cull_)
      L.nRanges = hfc::cullRanges(interval_, paramsDouble_, o, d, t0, t1, step, rays.seekExit,
                                  L.ranges, L.nRanges, kMaxRanges);
    if (L.nRanges == 0) {
      miss(i);
      continue;
    }
    L.k = L.ranges[0] - 1;
    L.fPrev = skipped;  // a skipped sample has the proven sign
    active[nActive++] = i;
  }
  while (nActive > 0) {
    // Split kTargetPoints over the active lanes (no lane past its last step); what a lane
    // near its end cannot take goes to the others, so every call is a full evaluator chunk.
    int budget = kTargetPoints;
    const int share = std::max(kTargetPoints / nActive, kMinChunk);
    auto rangeEnd = [&](int i) { return lanes[i].ranges[2 * lanes[i].range + 1]; };
    for (int a = 0; a < nActive; ++a) {
      const int i = active[a];
      count[a] = std::min(std::min(share, budget), rangeEnd(i) - lanes[i].k);
      budget -= count[a];
    }
    for (int a = 0; a < nActive && budget > 0; ++a) {
      const int i = active[a];
      const int extra = std::min(budget, std::min(kMaxChunk, rangeEnd(i) - lanes[i].k) - count[a]);
      if (extra > 0) count[a] += extra, budget -= extra;
    }
    int m = 0;
    for (int a = 0; a < nActive; ++a) {
      const int i = active[a];
      const int k0 = lanes[i].k + 1;
      const int c = count[a];
      stepPoints(rays.t0[i], rays.t1[i], step, k0, c, rays.ox[i], rays.oy[i], rays.oz[i],
                 rays.dx[i], rays.dy[i], rays.dz[i], &px_[m], &py_[m], &pz_[m]);
      start[a] = m;
      m += c;
    }
    eval(m);
    int still = 0;
    for (int a = 0; a < nActive; ++a) {
      const int i = active[a];
      Lane& L = lanes[i];
      const float* f = &f_[start[a]];
      const int c = count[a], k0 = L.k + 1;
      if (c == 0) {
        active[still++] = i;
        continue;
      }
      const int j = firstFound(f, c, rays.seekExit);
      // a sample before the first found one stopped at a loop cap: the ray ends there, a miss
      const int jc = hasLoops_ ? firstLoopCap(f, j) : c;
      if (jc < j) {
        ++stats_.loopCapHits;
        rays.steps[i] = std::max(k0 + jc, 1);
        L.state = LaneState::Miss;
        continue;
      }
      if (j < c) {
        const int k = k0 + j;
        rays.steps[i] = std::max(k, 1);
        if (k == 0) {
          L.state = LaneState::HitAtStart;
        } else {
          L.state = LaneState::Bracketed;
          L.a = tAt(i, k - 1);
          L.fa = j > 0 ? f[j - 1] : L.fPrev;
          L.b = tAt(i, k);
          L.fb = f[j];
        }
        continue;
      }
      L.k = k0 + c - 1;
      L.fPrev = f[c - 1];
      if (L.k >= rangeEnd(i)) {
        if (++L.range == L.nRanges) {
          miss(i);
          continue;
        }
        L.k = L.ranges[2 * L.range] - 1;
        L.fPrev = skipped;
      }
      active[still++] = i;
    }
    nActive = still;
  }
}

// The lanes that hit, refined now (intersect without deferRefine) or handed back with
// their brackets.
void ApproxKernel::refine(RayBatch& rays, Lane* lanes) {
  int idx[kMaxLanes], n = 0;
  float a[kMaxLanes], fa[kMaxLanes], b[kMaxLanes], fb[kMaxLanes];
  for (int i = 0; i < rays.n; ++i) {
    const Lane& L = lanes[i];
    if (L.state == LaneState::Bracketed) {
      a[n] = L.a, fa[n] = L.fa, b[n] = L.b, fb[n] = L.fb;
    } else if (L.state == LaneState::HitAtStart) {
      a[n] = b[n] = rays.t0[i], fa[n] = fb[n] = 0.0f;
    } else {
      continue;
    }
    idx[n++] = i;
  }
  if (rays.deferRefine) {
    for (int q = 0; q < n; ++q) {
      const int i = idx[q];
      rays.hit[i] = true;
      rays.t[i] = b[q];
      rays.a[i] = a[q], rays.fa[i] = fa[q], rays.fb[i] = fb[q];
    }
    return;
  }
  float ox[kMaxLanes], oy[kMaxLanes], oz[kMaxLanes], dx[kMaxLanes], dy[kMaxLanes], dz[kMaxLanes];
  float t[kMaxLanes], nx[kMaxLanes], ny[kMaxLanes], nz[kMaxLanes];
  for (int q = 0; q < n; ++q) {
    const int i = idx[q];
    ox[q] = rays.ox[i], oy[q] = rays.oy[i], oz[q] = rays.oz[i];
    dx[q] = rays.dx[i], dy[q] = rays.dy[i], dz[q] = rays.dz[i];
  }
  EntrySet e{n, ox, oy, oz, dx, dy, dz, a, fa, b, fb, t, nx, ny, nz};
  refineEntries(e);
  for (int q = 0; q < n; ++q) {
    const int i = idx[q];
    rays.hit[i] = true;
    rays.t[i] = t[q];
    rays.nx[i] = nx[q], rays.ny[i] = ny[q], rays.nz[i] = nz[q];
  }
}

void ApproxKernel::refineEntries(EntrySet& e) {
  for (int base = 0; base < e.n; base += kCapacity) {
    const int n = std::min(kCapacity, e.n - base);
    refineSlice(e, base, n);
    if (method_.normals == NormalMode::CentralDifference) centralNormals(e, base, n);
  }
}

// Step 3 (safeguarded Newton on the bracket) and step 4 (gradient normal) for entries
// [base, base + n): every entry still iterating gets one evaluation of f and grad f at its
// current t per iteration, all in one evaluator call.
void ApproxKernel::refineSlice(EntrySet& e, int base, int n) {
  const float tol = method_.tolerance;
  if (static_cast<int>(iters_.size()) < n) {
    for (auto* v : {&iters_, &live_}) v->resize(n);
    for (auto* v : {&g_, &egx_, &egy_, &egz_}) v->resize(n);
    bisect_.resize(n);
  }
  int* iters = iters_.data();
  int* live = live_.data();
  float *g = g_.data(), *gxs = egx_.data(), *gys = egy_.data(), *gzs = egz_.data();
  float* t = e.t + base;
  const float *ox = e.ox + base, *oy = e.oy + base, *oz = e.oz + base;
  const float *dx = e.dx + base, *dy = e.dy + base, *dz = e.dz + base;
  float *A = e.a + base, *FA = e.fa + base, *B = e.b + base, *FB = e.fb + base;
  // With pruning the bracket ends' values are taken again from the refinement tapes. The near
  // end's comes from the first evaluation below, at t = A on the same tapes (evalGrad's value
  // is eval's bit for bit), except where a double re-evaluation may mark it (bisect needs it
  // first).
  const bool nearFromFirst = cells_ && !resample_;
  if (cells_)
    refineBracketValues(ox, oy, oz, dx, dy, dz, A, nearFromFirst ? nullptr : FA, B, FB, n);
  uint8_t* bisect = bisect_.data();
  for (int q = 0; q < n; ++q) {
    // docs/ray_methods.md, "Float overflow": an end whose sign came from double (float has
    // no value there, nor a gradient) is refined by bisection on the samples' signs
    bisect[q] = resample_ && (hfc::DoubleResampler::fromDouble(FA[q]) ||
                              hfc::DoubleResampler::fromDouble(FB[q]));
    t[q] = A[q];  // Newton from the near end finds the first root of a multi-root bracket
    if (A[q] == B[q]) {
      iters[q] = 0;  // hit at t0
    } else {
      float r = std::ceil(std::log2((B[q] - A[q]) / tol));
      iters[q] = r >= 1.0f ? static_cast<int>(std::min(r, float(kNewtonMaxIterations))) : 1;
    }
  }
  auto evalAt = [&](const int* which, int m) {
    for (int j = 0; j < m; ++j) {
      const int q = which[j];
      px_[j] = ox[q] + t[q] * dx[q];
      py_[j] = oy[q] + t[q] * dy[q];
      pz_[j] = oz[q] + t[q] * dz[q];
    }
    evalGrad(m);
    for (int j = 0; j < m; ++j) {
      const int q = which[j];
      g[q] = f_[j], gxs[q] = gx_[j], gys[q] = gy_[j], gzs[q] = gz_[j];
    }
  };
  for (int q = 0; q < n; ++q) live[q] = q;
  evalAt(live, n);
  if (nearFromFirst)
    for (int q = 0; q < n; ++q)
      if (A[q] != B[q]) FA[q] = g[q];
  int nLive = 0;
  for (int q = 0; q < n; ++q)
    if (iters[q] > 0) live[nLive++] = q;
  for (int it = 0; nLive > 0; ++it) {
    for (int j = 0; j < nLive; ++j) {
      const int q = live[j];
      if (bisect[q]) {
        t[q] = 0.5f * (A[q] + B[q]);
        continue;
      }
      const float gp = gxs[q] * dx[q] + gys[q] * dy[q] + gzs[q] * dz[q];
      const float step = g[q] / gp;
      float c = t[q] - step;
      // a Newton step below tol/16 has converged: take it and stop (the bracket test would
      // otherwise reject it at an end point and bisect away from the root)
      const bool converged =
          gp != 0.0f && std::fabs(step) < tol * kNewtonConverged && c >= A[q] && c <= B[q];
      if (converged) iters[q] = it + 1;
      if (!converged && (gp == 0.0f || !(c > A[q] && c < B[q]))) {
        c = A[q] - FA[q] * (B[q] - A[q]) / (FB[q] - FA[q]);
        if (!(c > A[q] && c < B[q])) c = 0.5f * (A[q] + B[q]);
      }
      t[q] = c;
    }
    evalAt(live, nLive);
    int still = 0;
    for (int j = 0; j < nLive; ++j) {
      const int q = live[j];
      if (g[q] > 0.0f)
        B[q] = t[q], FB[q] = g[q];
      else
        A[q] = t[q], FA[q] = g[q];
      if (it + 1 < iters[q] && !(B[q] - A[q] < tol)) live[still++] = q;
    }
    nLive = still;
  }
  if (resample_) {
    // a bisected bracket's hit is its found end, B (as the GPU): the gradient there
    int m = 0;
    for (int q = 0; q < n; ++q)
      if (bisect[q] && A[q] != B[q]) t[q] = B[q], live[m++] = q;
    if (m > 0) evalAt(live, m);
  }
  for (int q = 0; q < n; ++q) {
    Vec3 nrm = safeNormalize(Vec3{-gxs[q], -gys[q], -gzs[q]});
    if (resample_ && !std::isfinite(gxs[q] + gys[q] + gzs[q])) {
      // no finite float gradient: the double one, as the GPU
      float d[3];
      const float tq = t[q];
      if (resampler_.normalAt(ox[q] + tq * dx[q], oy[q] + tq * dy[q], oz[q] + tq * dz[q], d))
        nrm = {d[0], d[1], d[2]};
    }
    if (!std::isfinite(nrm[0] + nrm[1] + nrm[2]) || glm::dot(nrm, nrm) == 0.0f)
      nrm = {-dx[q], -dy[q], -dz[q]};  // no gradient: face the ray
    e.nx[base + q] = nrm[0], e.ny[base + q] = nrm[1], e.nz[base + q] = nrm[2];
  }
}

// With pruning, the search's f at the bracket ends came from its sign-only tapes: the values
// the refinement starts from (the regula falsi step uses them) are taken again from the
// refinement tapes, which give the full tape's values, so the refined hits are the same.
void ApproxKernel::refineBracketValues(const float* ox, const float* oy, const float* oz,
                                       const float* dx, const float* dy, const float* dz,
                                       const float* a, float* fa, const float* b, float* fb,
                                       int n) {
  const int per = fa ? 2 : 1;  // points per entry: the near end (where fa is given), the far end
  for (int base = 0; base < n; base += kCapacity / 2) {
    const int m = std::min(kCapacity / 2, n - base);
    for (int j = 0; j < m; ++j) {
      const int q = base + j;
      const int k = per * j;
      if (fa)
        px_[k] = ox[q] + a[q] * dx[q], py_[k] = oy[q] + a[q] * dy[q], pz_[k] = oz[q] + a[q] * dz[q];
      const int f = k + per - 1;
      px_[f] = ox[q] + b[q] * dx[q], py_[f] = oy[q] + b[q] * dy[q], pz_[f] = oz[q] + b[q] * dz[q];
    }
    hfc::CellTapeEvaluator& c = *refineCells_;
    const long before = c.ops(), instrBefore = c.instructions();
    c.eval(px_.data(), py_.data(), pz_.data(), f_.data(), per * m);
    if (resample_) resampler_.resample(px_.data(), py_.data(), pz_.data(), f_.data(), per * m);
    stats_.points += per * m;
    stats_.ops += c.ops() - before;
    stats_.instructions += c.instructions() - instrBefore;
    for (int j = 0; j < m; ++j) {
      const int q = base + j;
      if (a[q] == b[q]) continue;  // hit at t0: no bracket
      if (fa) fa[q] = f_[per * j];
      fb[q] = f_[per * j + per - 1];
    }
  }
}

// The `normals = central` option: central differences with h = 1e-3 per axis.
void ApproxKernel::centralNormals(EntrySet& e, int base, int n) {
  const int per = kCapacity / 6;
  for (int s0 = base; s0 < base + n; s0 += per) {
    const int m = std::min(per, base + n - s0);
    for (int q = 0; q < m; ++q) {
      const int i = s0 + q;
      const float x = e.ox[i] + e.t[i] * e.dx[i];
      const float y = e.oy[i] + e.t[i] * e.dy[i];
      const float z = e.oz[i] + e.t[i] * e.dz[i];
      for (int k = 0; k < 6; ++k) {
        const float h = (k & 1) ? -kCentralStep : kCentralStep;
        px_[6 * q + k] = x + (k / 2 == 0 ? h : 0.0f);
        py_[6 * q + k] = y + (k / 2 == 1 ? h : 0.0f);
        pz_[6 * q + k] = z + (k / 2 == 2 ? h : 0.0f);
      }
    }
    {
      // the full tape: the six samples may lie in cells with different pruned tapes
      auto cells = std::move(cells_);
      eval(6 * m);
      cells_ = std::move(cells);
    }
    for (int q = 0; q < m; ++q) {
      const int i = s0 + q;
      const float* v = &f_[6 * q];
      Vec3 grad{(v[0] - v[1]) / (2 * kCentralStep), (v[2] - v[3]) / (2 * kCentralStep),
                (v[4] - v[5]) / (2 * kCentralStep)};
      Vec3 nrm = safeNormalize(-grad);
      float dn[3];
      if (resample_ && std::any_of(v, v + 6, hfc::DoubleResampler::fromDouble) &&
          resampler_.normalAt(e.ox[i] + e.t[i] * e.dx[i], e.oy[i] + e.t[i] * e.dy[i],
                              e.oz[i] + e.t[i] * e.dz[i], dn))
        nrm = {dn[0], dn[1], dn[2]};  // a value came from double: the double gradient
      if (!std::isfinite(nrm[0] + nrm[1] + nrm[2]) || glm::dot(nrm, nrm) == 0.0f)
        nrm = {-e.dx[i], -e.dy[i], -e.dz[i]};
      e.nx[i] = nrm[0], e.ny[i] = nrm[1], e.nz[i] = nrm[2];
    }
  }
}

void ApproxKernel::colors(const float* xs, const float* ys, const float* zs, float* r, float* g,
                          float* b, int n) {
  float* const* attrPtrs = attrPtrs_.data();
  const int sd = sDim_;
  for (int base = 0; base < n; base += kCapacity) {
    const int m = std::min(kCapacity, n - base);
    eval_.evalWithAttrs(xs + base, ys + base, zs + base, f_.data(), attrPtrs, m);
    noteLoopCap();
    for (int j = 0; j < m; ++j) {
      r[base + j] = sd > 0 ? attrPtrs[0][j] : 0.0f;
      g[base + j] = sd > 1 ? attrPtrs[1][j] : 0.0f;
      b[base + j] = sd > 2 ? attrPtrs[2][j] : 0.0f;
    }
  }
}

}  // namespace frep::cpu
