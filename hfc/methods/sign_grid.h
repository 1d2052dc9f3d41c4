// Empty-space skipping for the sign search: a uniform grid over the scene box in which
// interval arithmetic has proven, cell by cell, that f keeps one sign (wholly outside, f < 0,
// or wholly inside, f >= 0). A sign search never needs to evaluate a sample that lies in a
// cell of the sign it is stepping through, so the searches walk the grid (jumping over empty
// regions with a per-cell distance to the nearest other cell) and evaluate only the samples
// near the other cells; the bracket they find is the one the plain
// search finds (docs/ray_methods.md, "Sign grid"). Built once per model, box and parameters.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "hfc/eval/evaluators.h"
#include "hfc/ir/ir.h"

namespace hfc {

enum class CellSign : int8_t { Outside = -1, Unknown = 0, Inside = 1 };

// The relative margin before an enclosure's sign counts as proven.
constexpr double kSignMargin = 1e-4;
// The sign an enclosure proves: Outside when hi < -m, Inside when lo > m, with
// m = kSignMargin (1 + the larger finite |end|), so the float evaluator agrees with it at
// every point; Unknown otherwise, and for an empty enclosure.
CellSign classifyEnclosure(Interval v);

struct SignGridOptions {
  int resolution = 64;  // cells along the box's longest side (0: no grid)
  int threads = 0;      // build threads; 0 = all cores
  // Build budget: a level that would take the build past either is not refined (its
  // blocks stay undecided), so a costly model gets a coarser grid, never a wrong one.
  long maxEvaluations = 400000;
  double maxMilliseconds = 3000;
};

struct SignGridStats {
  long cells = 0, outside = 0, inside = 0;  // unknown = cells - outside - inside
  long evaluations = 0;                     // interval evaluations the build made
  double milliseconds = 0;
  bool coarse = false;  // the budget stopped the refinement before the finest level
};

class SignGrid {
 public:
  SignGrid() = default;
  // Classifies every cell of the box [lo, hi] with f's interval enclosure (parameters a[] as
  // given), coarse blocks first and only the undecided ones subdivided. A cell is given a sign
  // only with a margin (|f| > 1e-4 (1 + |f|max) over the cell), so the float evaluator agrees
  // with it at every sample.
  static SignGrid build(const Program& program, std::span<const double> params, const double lo[3],
                        const double hi[3], const SignGridOptions& opt);

  const int* dims() const { return dims_; }
  CellSign at(int i, int j, int k) const {
    return static_cast<CellSign>(cells_[(static_cast<size_t>(k) * dims_[1] + j) * dims_[0] + i]);
  }
  // The cell's sign at a point (clamped to the grid); the cell bounds are lo + index * size.
  CellSign at(const float p[3]) const {
    int c[3];
    for (int a = 0; a < 3; ++a) c[a] = cellCoord((p[a] - lo_[a]) * invCell_[a], dims_[a]);
    return at(c[0], c[1], c[2]);
  }
  // The cell coordinate of x = (p - lo) / size along an axis of n cells: floor(x) clamped to
  // [0, n - 1] (0 for NaN), without branches or a floor call, so loops over points vectorise.
  static int cellCoord(float x, int n) {
    const float xn = static_cast<float>(n);
    const float xc = x >= -1.0f ? (x <= xn ? x : xn) : -1.0f;  // NaN: -1
    const int ti = static_cast<int>(xc);                       // towards zero
    const int q = ti - (static_cast<float>(ti) > xc ? 1 : 0);  // floor
    return q < 0 ? 0 : (q > n - 1 ? n - 1 : q);
  }
  CellSign atIndex(size_t cell) const { return static_cast<CellSign>(cells_[cell]); }
  const float* lo() const { return lo_; }
  const float* cellSize() const { return cell_; }
  const float* invCellSize() const { return invCell_; }
  // The walk's distance field for searches that skip `skip` cells (Outside or Inside), one
  // byte per cell in the order of at(i, j, k).
  const uint8_t* distances(CellSign skip) const {
    return skip == CellSign::Outside ? distOutside_.data() : distInside_.data();
  }
  bool empty() const { return cells_.empty(); }
  const SignGridStats& stats() const { return stats_; }

  // The parts of the ray o + t d, t in [t0, t1], that lie in cells not proven to have sign
  // `skip` (d need not be unit). Written in increasing t as [ta, tb] pairs into spans (at
  // most maxSpans pairs; past that the last span runs to t1); returns the number of spans.
  // stopLength > 0: the walk ends after a cell of the opposite proven sign that the ray
  // crosses over at least this length (a search stepping less than half of it surely stops
  // in that cell).
  int searchSpans(const float o[3], const float d[3], float t0, float t1, CellSign skip,
                  float* spans, int maxSpans, float stopLength = 0) const;

 private:
  void computeDistances();

  int dims_[3] = {0, 0, 0};
  float lo_[3] = {0, 0, 0}, cell_[3] = {1, 1, 1}, invCell_[3] = {1, 1, 1};
  std::vector<int8_t> cells_;
  // Per cell, the Chebyshev distance (in cells, capped) to the nearest cell not proven
  // outside (distOutside_) or not proven inside (distInside_); 0 for such a cell itself. The
  // walk jumps over the cube of cells this many minus one around it.
  std::vector<uint8_t> distOutside_, distInside_;
  SignGridStats stats_;
};

// The last sample index of a sign search over [t0, t1] (t0 <= t1): the first k >= 1 with
// t_k = min(t0 + k step, t1) == t1, capped at maxSteps.
inline int lastSampleIndex(float t0, float t1, float step, int maxSteps) {
  const float q = (t1 - t0) / step;
  int k = !(q < static_cast<float>(maxSteps)) ? maxSteps + 1
                                              : (q < 1.0f ? 1 : static_cast<int>(q + 1.0f));
  while (k > 1 && t0 + static_cast<float>(k - 1) * step >= t1) --k;
  while (k <= maxSteps && t0 + static_cast<float>(k) * step < t1) ++k;
  return k < maxSteps ? k : maxSteps;
}

// The sign-search sample indices k (t_k = min(t0 + k step, t1), k = 0..last) that a search
// skipping `skip` cells must evaluate: every sample within the spans, the samples just
// outside each end (the neighbour a bracket needs), and one more on each side (a margin for
// rounding). Ranges [first, last] in
// increasing order, merged; returns the count (at most maxRanges, the last widened to fit).
int searchRanges(const SignGrid& grid, const float o[3], const float d[3], float t0, float t1,
                 float step, int last, CellSign skip, int* ranges, int maxRanges);
// The same from spans already found ([ta, tb] pairs in increasing t, e.g. by a traced proxy).
int rangesFromSpans(const float* spans, int nSpans, float t0, float step, int last, int* ranges,
                    int maxRanges);

}  // namespace hfc
