// The extent search of auto-framing: an octree-like subdivision of the box with f's interval
// enclosure, then the same inside the extent found, until it stops shrinking.
#include "render/auto_frame.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>
#include <vector>

#include "hfc/eval/evaluators.h"
#include "hfc/methods/cell_block.h"

namespace frep {

namespace {

// A cell can be shown only where f > 0 may hold (the renderers' inside is f > 0, and a point
// with no value is outside), so a cell is outside when its enclosure is empty or at most 0.
bool provenOutside(hfc::Interval v) { return v.empty() || v.hi <= 0; }

struct PassResult {
  bool found = false;
  double lo[3], hi[3];  // the blocks not proven outside
  double cell = 0;      // the grid's largest cell side
  long evaluations = 0;
  bool cut = false;  // the budget stopped it: blocks left undecided count as not outside
};

// One search of [lo, hi] on a grid of `resolution` cells on the long side, coarse blocks first
// and only the undecided ones subdivided. Stops refining when `deadline` passes.
PassResult searchPass(const hfc::IntervalEvaluator& eval, std::span<const double> params,
                      const double lo[3], const double hi[3], int resolution,
                      std::chrono::steady_clock::time_point deadline) {
  PassResult r;
  double ext[3], longest = 0;
  for (int a = 0; a < 3; ++a) longest = std::max(longest, ext[a] = hi[a] - lo[a]);
  int dims[3];
  double cell[3];
  for (int a = 0; a < 3; ++a) {
    dims[a] = std::max(1, static_cast<int>(std::ceil(ext[a] / (longest / resolution) - 1e-9)));
    cell[a] = ext[a] / dims[a];
    r.cell = std::max(r.cell, cell[a]);
  }
  int mn[3] = {dims[0], dims[1], dims[2]}, mx[3] = {0, 0, 0};
  auto keep = [&](const hfc::CellBlock& b) {
    r.found = true;
    for (int a = 0; a < 3; ++a) mn[a] = std::min(mn[a], b.lo[a]), mx[a] = std::max(mx[a], b.hi[a]);
  };
  const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<hfc::CellBlock> level{hfc::CellBlock{{0, 0, 0}, {dims[0], dims[1], dims[2]}}}, next;
  std::vector<char> outside;
  while (!level.empty()) {
    if (std::chrono::steady_clock::now() > deadline) {
      r.cut = true;
      for (const hfc::CellBlock& b : level) keep(b);
      break;
    }
    r.evaluations += static_cast<long>(level.size());
    outside.assign(level.size(), 0);
    std::atomic<size_t> nextIndex{0};
    auto work = [&] {
      for (size_t i; (i = nextIndex.fetch_add(16)) < level.size();)
        for (size_t j = i; j < std::min(i + 16, level.size()); ++j) {
          hfc::Interval x[3];
          for (int a = 0; a < 3; ++a)
            x[a] = {lo[a] + level[j].lo[a] * cell[a], lo[a] + level[j].hi[a] * cell[a]};
          outside[j] = provenOutside(eval.eval(std::span<const hfc::Interval>(x, 3), params));
        }
    };
    const int n = static_cast<int>(std::min<size_t>(threads, (level.size() + 15) / 16));
    std::vector<std::thread> pool;
    for (int t = 1; t < n; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    next.clear();
    for (size_t i = 0; i < level.size(); ++i) {
      if (outside[i]) continue;
      const hfc::CellBlock& b = level[i];
      if (b.hi[0] - b.lo[0] > 1 || b.hi[1] - b.lo[1] > 1 || b.hi[2] - b.lo[2] > 1)
        hfc::splitBlock(b, next);
      else
        keep(b);
    }
    level.swap(next);
  }
  for (int a = 0; a < 3; ++a) {
    r.lo[a] = lo[a] + mn[a] * cell[a];
    r.hi[a] = mx[a] == dims[a] ? hi[a] : lo[a] + mx[a] * cell[a];
  }
  return r;
}

double longSide(const double lo[3], const double hi[3]) {
  return std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
}

std::string vec(Vec3 v) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.9g %.9g %.9g)", v[0], v[1], v[2]);
  return b;
}

}  // namespace

Framing findFraming(const hfc::Program& program, std::span<const double> params, Vec3 lo, Vec3 hi,
                    const FramingOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  const auto deadline =
      start + std::chrono::microseconds(static_cast<long>(1000 * opt.maxMilliseconds));
  Framing f;
  f.searchedMin = lo, f.searchedMax = hi;
  hfc::IntervalEvaluator eval(program);
  std::vector<double> p(std::max(program.aDim, 1), 0.0);
  for (size_t i = 0; i < p.size() && i < params.size(); ++i) p[i] = params[i];
  double cur[2][3], cell = 0;
  for (int a = 0; a < 3; ++a) cur[0][a] = lo[a], cur[1][a] = hi[a];
  for (int pass = 0; pass < opt.maxPasses; ++pass) {
    PassResult r = searchPass(eval, p, cur[0], cur[1], opt.resolution, deadline);
    ++f.passes;
    f.evaluations += r.evaluations;
    if (!r.found) {
      // Nothing here; a later pass searched only what the earlier ones could not prove
      // outside, so nothing anywhere.
      f.found = false;
      break;
    }
    f.found = true;
    const double before = longSide(cur[0], cur[1]);
    for (int a = 0; a < 3; ++a) cur[0][a] = r.lo[a], cur[1][a] = r.hi[a];
    cell = r.cell;
    if (r.cut || longSide(cur[0], cur[1]) > 0.75 * before) break;
  }
  if (f.found) {
    // A margin of a share of the extent, at least a hundredth of the last pass's cell.
    const double m = std::max(opt.marginShare * longSide(cur[0], cur[1]), 1e-2 * cell);
    for (int a = 0; a < 3; ++a) {
      f.extentMin[a] = static_cast<float>(cur[0][a]);
      f.extentMax[a] = static_cast<float>(cur[1][a]);
      f.boxMin[a] = std::max(lo[a], static_cast<float>(cur[0][a] - m));
      f.boxMax[a] = std::min(hi[a], static_cast<float>(cur[1][a] + m));
    }
  } else {
    f.boxMin = lo, f.boxMax = hi;
  }
  f.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return f;
}

Framing findFraming(const hfc::Program& program, const Scene& scene, const FramingOptions& opt) {
  return findFraming(program, scene.params, scene.boxMin, scene.boxMax, opt);
}

void applyFraming(Scene& scene, const Framing& framing) {
  if (!framing.found) return;
  scene.boxMin = framing.boxMin;
  scene.boxMax = framing.boxMax;
}

std::string describeFraming(const Framing& f) {
  char tail[96];
  std::snprintf(tail, sizeof tail, " (%d passes, %ld interval evaluations, %.0f ms)", f.passes,
                f.evaluations, f.milliseconds);
  if (!f.found)
    return "framing: no surface found in the box " + vec(f.searchedMin) + ".." +
           vec(f.searchedMax) + "; the whole box is framed" + tail;
  return "framing: extent " + vec(f.extentMin) + ".." + vec(f.extentMax) + ", box " +
         vec(f.boxMin) + ".." + vec(f.boxMax) + tail;
}

}  // namespace frep
