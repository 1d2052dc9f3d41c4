// The sign grid (sign_grid.h): a level-by-level interval classification of the box, and the
// 3D DDA walk (Amanatides and Woo) that turns a ray into the spans a sign search must sample.
#include "hfc/methods/sign_grid.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "hfc/eval/evaluators.h"
#include "hfc/methods/cell_block.h"

namespace hfc {

namespace {

constexpr double kCellPad = 1e-3;  // each block's box grows by this share of a cell

}  // namespace

CellSign classifyEnclosure(Interval v) {
  if (v.empty() || !(v.hi < 0 || v.lo > 0)) return CellSign::Unknown;
  double mag = 0;
  for (double e : {v.lo, v.hi})
    if (std::isfinite(e)) mag = std::max(mag, std::fabs(e));
  const double m = kSignMargin * (1 + mag);
  if (v.hi < -m) return CellSign::Outside;
  if (v.lo > m) return CellSign::Inside;
  return CellSign::Unknown;
}

SignGrid SignGrid::build(const Program& program, std::span<const double> params, const double lo[3],
                         const double hi[3], const SignGridOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  SignGrid g;
  if (opt.resolution <= 0) return g;
  double ext[3], longest = 0;
  for (int a = 0; a < 3; ++a) longest = std::max(longest, ext[a] = hi[a] - lo[a]);
  if (!(longest > 0)) return g;
  const double target = longest / opt.resolution;
  for (int a = 0; a < 3; ++a) {
    g.dims_[a] = std::max(1, static_cast<int>(std::ceil(ext[a] / target - 1e-9)));
    g.lo_[a] = static_cast<float>(lo[a]);
    g.cell_[a] = static_cast<float>(ext[a] / g.dims_[a]);
    g.invCell_[a] = 1.0f / g.cell_[a];
  }
  const size_t count = static_cast<size_t>(g.dims_[0]) * g.dims_[1] * g.dims_[2];
  g.cells_.assign(count, static_cast<int8_t>(CellSign::Unknown));
  g.stats_.cells = static_cast<long>(count);

  IntervalEvaluator interval(program);
  std::vector<double> p(std::max(program.aDim, 1), 0.0);
  for (size_t i = 0; i < p.size() && i < params.size(); ++i) p[i] = params[i];
  auto enclose = [&](const CellBlock& b) {
    Interval x[3];
    for (int a = 0; a < 3; ++a) {
      const double c = ext[a] / g.dims_[a];
      x[a] = {lo[a] + (b.lo[a] - kCellPad) * c, lo[a] + (b.hi[a] + kCellPad) * c};
    }
    return classifyEnclosure(interval.eval(std::span<const Interval>(x, 3), p));
  };

  const int threads = opt.threads > 0
                          ? opt.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<CellBlock> level{CellBlock{{0, 0, 0}, {g.dims_[0], g.dims_[1], g.dims_[2]}}}, next;
  std::vector<CellSign> signs;
  auto elapsedMs = [&] {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
  };
  while (!level.empty()) {
    if (g.stats_.evaluations + static_cast<long>(level.size()) > opt.maxEvaluations ||
        elapsedMs() > opt.maxMilliseconds) {
      g.stats_.coarse = true;  // these blocks stay undecided
      break;
    }
    g.stats_.evaluations += static_cast<long>(level.size());
    signs.assign(level.size(), CellSign::Unknown);
    std::atomic<size_t> nextIndex{0};
    auto work = [&] {
      for (size_t i; (i = nextIndex.fetch_add(16)) < level.size();)
        for (size_t j = i; j < std::min(i + 16, level.size()); ++j) signs[j] = enclose(level[j]);
    };
    const int n = static_cast<int>(std::min<size_t>(threads, (level.size() + 15) / 16));
    std::vector<std::thread> pool;
    for (int t = 1; t < n; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    next.clear();
    for (size_t i = 0; i < level.size(); ++i) {
      const CellBlock& b = level[i];
      if (signs[i] == CellSign::Unknown) {
        if (b.hi[0] - b.lo[0] > 1 || b.hi[1] - b.lo[1] > 1 || b.hi[2] - b.lo[2] > 1)
          splitBlock(b, next);
        continue;
      }
      for (int k = b.lo[2]; k < b.hi[2]; ++k)
        for (int j = b.lo[1]; j < b.hi[1]; ++j)
          for (int i2 = b.lo[0]; i2 < b.hi[0]; ++i2)
            g.cells_[(static_cast<size_t>(k) * g.dims_[1] + j) * g.dims_[0] + i2] =
                static_cast<int8_t>(signs[i]);
    }
    level.swap(next);
  }
  if (!g.cells_.empty()) g.computeDistances();
  for (int8_t c : g.cells_) {
    g.stats_.outside += c == static_cast<int8_t>(CellSign::Outside);
    g.stats_.inside += c == static_cast<int8_t>(CellSign::Inside);
  }
  g.stats_.milliseconds =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return g;
}

// Two-pass chamfer with the 26-neighbourhood and unit weights: the exact Chebyshev distance
// (capped at 255) from every cell to the nearest seed cell.
static void chebyshev(const std::vector<int8_t>& cells, const int dims[3], int8_t skip,
                      std::vector<uint8_t>& dist) {
  const int nx = dims[0], ny = dims[1], nz = dims[2];
  dist.resize(cells.size());
  for (size_t i = 0; i < cells.size(); ++i) dist[i] = cells[i] == skip ? 255 : 0;
  auto at = [&](int x, int y, int z) -> uint8_t& {
    return dist[(static_cast<size_t>(z) * ny + y) * nx + x];
  };
  auto relax = [&](int x, int y, int z, int sgn) {
    uint8_t& v = at(x, y, z);
    if (v == 0) return;
    int best = v;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          // neighbours already visited in this pass's raster order
          const int order = dz * 9 + dy * 3 + dx;
          if (sgn * order >= 0) continue;
          const int X = x + dx, Y = y + dy, Z = z + dz;
          if (X < 0 || Y < 0 || Z < 0 || X >= nx || Y >= ny || Z >= nz) continue;
          best = std::min(best, at(X, Y, Z) + 1);
        }
    v = static_cast<uint8_t>(std::min(best, 255));
  };
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) relax(x, y, z, 1);
  for (int z = nz - 1; z >= 0; --z)
    for (int y = ny - 1; y >= 0; --y)
      for (int x = nx - 1; x >= 0; --x) relax(x, y, z, -1);
}

void SignGrid::computeDistances() {
  chebyshev(cells_, dims_, static_cast<int8_t>(CellSign::Outside), distOutside_);
  chebyshev(cells_, dims_, static_cast<int8_t>(CellSign::Inside), distInside_);
}

int SignGrid::searchSpans(const float o[3], const float d[3], float t0, float t1, CellSign skip,
                          float* spans, int maxSpans, float stopLength) const {
  if (!(t0 <= t1) || maxSpans <= 0) return 0;
  if (cells_.empty() || skip == CellSign::Unknown) {
    spans[0] = t0, spans[1] = t1;
    return 1;
  }
  const uint8_t* dist = skip == CellSign::Outside ? distOutside_.data() : distInside_.data();
  float inv[3];
  for (int a = 0; a < 3; ++a) inv[a] = 1.0f / d[a];  // +-inf for an axis-parallel ray
  const float nudge = 1e-5f * std::min(cell_[0], std::min(cell_[1], cell_[2]));
  int n = 0;
  bool open = false;  // the previous cell extended spans[n - 1]
  float t = t0;
  for (int guard = 4 * (dims_[0] + dims_[1] + dims_[2]) + 16; guard > 0; --guard) {
    // the cell the ray is in just after t (a point on a boundary belongs to the next one)
    const float tq = t + nudge + 4e-7f * std::fabs(t);
    int c[3];
    for (int a = 0; a < 3; ++a) {
      const int q = static_cast<int>(std::floor((o[a] + tq * d[a] - lo_[a]) * invCell_[a]));
      c[a] = std::clamp(q, 0, dims_[a] - 1);
    }
    const size_t cell = (static_cast<size_t>(c[2]) * dims_[1] + c[1]) * dims_[0] + c[0];
    const int dc = dist[cell];
    // Leave the cube of cells within r of c: all proven `skip` when dc > 0 (r = dc - 1),
    // the cell itself when dc = 0.
    const int r = dc > 0 ? dc - 1 : 0;
    float tExit = t1;
    for (int a = 0; a < 3; ++a) {
      if (d[a] > 0)
        tExit =
            std::min(tExit, (lo_[a] + static_cast<float>(c[a] + r + 1) * cell_[a] - o[a]) * inv[a]);
      else if (d[a] < 0)
        tExit = std::min(tExit, (lo_[a] + static_cast<float>(c[a] - r) * cell_[a] - o[a]) * inv[a]);
    }
    // On a boundary after rounding: move on by a little (enough to change t's float value).
    if (!(tExit > t)) tExit = std::min(t + nudge + 4e-7f * std::fabs(t), t1);
    if (dc == 0) {
      if (open) {
        spans[2 * n - 1] = tExit;
      } else if (n == maxSpans) {
        spans[2 * n - 1] = t1;  // out of room: search the rest
        return n;
      } else {
        spans[2 * n] = t, spans[2 * n + 1] = tExit;
        ++n;
        open = true;
      }
    } else {
      open = false;
    }
    // A cell proven to have the sign the search looks for ends it: its first sample is found.
    if (tExit >= t1) return n;
    if (stopLength > 0 && dc == 0 && cells_[cell] == -static_cast<int8_t>(skip) &&
        tExit - t >= stopLength)
      return n;
    t = tExit;
  }
  // Past the walk's guard (rounding kept it from progressing): search what is left.
  if (n == 0 || !open) {
    if (n == maxSpans) --n;
    spans[2 * n] = t, ++n;
  }
  spans[2 * n - 1] = t1;
  return n;
}

int searchRanges(const SignGrid& grid, const float o[3], const float d[3], float t0, float t1,
                 float step, int last, CellSign skip, int* ranges, int maxRanges) {
  constexpr int kMaxSpans = 64;
  float spans[2 * kMaxSpans];
  const int ns = grid.searchSpans(o, d, t0, t1, skip, spans, kMaxSpans, 3 * step);
  return rangesFromSpans(spans, ns, t0, step, last, ranges, maxRanges);
}

int rangesFromSpans(const float* spans, int ns, float t0, float step, int last, int* ranges,
                    int maxRanges) {
  int n = 0;
  const float maxK = static_cast<float>(last);
  for (int s = 0; s < ns; ++s) {
    const float qa = std::clamp(std::floor((spans[2 * s] - t0) / step) - 1.0f, 0.0f, maxK);
    const float qb = std::clamp(std::ceil((spans[2 * s + 1] - t0) / step) + 1.0f, 0.0f, maxK);
    const int ka = static_cast<int>(qa), kb = static_cast<int>(qb);
    if (n > 0 && ka <= ranges[2 * n - 1] + 1) {
      ranges[2 * n - 1] = std::max(ranges[2 * n - 1], kb);
    } else if (n == maxRanges) {
      ranges[2 * n - 1] = last;
      return n;
    } else {
      ranges[2 * n] = ka, ranges[2 * n + 1] = kb;
      ++n;
    }
  }
  return n;
}

}  // namespace hfc
