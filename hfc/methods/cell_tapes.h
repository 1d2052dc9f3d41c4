// Interval tape pruning per cell of the sign grid. Over a cell, interval evaluation tells
// which operand of a min, max, R-function (| & \) or Select decides the result there; the
// cell's tape replaces such a node by its surviving operand and drops what only the other
// operand needed. Cells with the same choices share one pruned Program. Two kinds of choice
// (docs/ray_methods.md, "Tape pruning per cell"):
//   exact: min/max with one operand below the other by a margin, a Select with a decided
//     condition: the value is the same, bit for bit, at every point of the cell; with sign
//     choices also a sum with an exp below 2^-30 of the other operand (the gradient is not);
//   sign: where only the sign and zero set of a value matter (the result, and the operands of
//     R-functions, min, max, Neg, Select branches and positive scalings of such values), an
//     R-function, min or max whose sign is decided by one operand (f1 | f2 with f2 < 0: the
//     sign, zero set and the gradient on it are f1's): the value off the surface changes.
// Nothing inside an If or Loop region, nothing a stored variable or attribute s[] needs and
// nothing with a possible domain error is pruned; hfBlendUni/hfBlendInt are arithmetic in the
// IR, so their operands are value contexts and only exact choices apply inside them.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "hfc/eval/evaluators.h"
#include "hfc/ir/ir.h"
#include "hfc/methods/sign_grid.h"

namespace hfc {

// The analysis of one Program: which instructions may be pruned and in which way.
class TapePruner {
 public:
  // signChoices false: the exact choices only (the pruned program's value is the full one's).
  explicit TapePruner(const Program& p, bool signChoices = true);
  // One byte per prunable instruction (0: keep; 1, 2, 3: operand a, b or c survives) for the
  // box x[i] in box[i]. Thread-safe.
  void choose(const Interval box[3], std::span<const double> params, uint8_t* choice) const;
  // The program with the chosen nodes replaced by their survivors (dead code removed).
  Program prune(const uint8_t* choice) const;
  int prunableCount() const { return static_cast<int>(prunable_.size()); }
  // The instruction index of each prunable node, in the order of choose()'s bytes.
  const std::vector<int>& prunableInstructions() const { return prunable_; }
  // An upper bound of the ops (as opCount counts them) any choice can remove: those reachable
  // from the operands of the nodes that can be chosen at all.
  int removableOps() const;
  const Program& program() const { return prog_; }
  // Arithmetic ops the result needs (leaves, constants and loads not counted).
  static int opCount(const Program& p);

 private:
  Program prog_;
  std::vector<int> prunable_;  // instruction indices
  std::vector<uint8_t> sign_;  // per instruction: 1 when only its sign matters
  std::vector<uint8_t> inRegion_;
};

// Ops per point of the program's evaluation tape (attributes and dead code left out).
int evaluationOps(const Program& p);

struct CellTapeOptions {
  int threads = 0;          // analysis threads; 0 = all cores
  bool signChoices = true;  // false: exact choices only (values bit-identical to the full tape)
};

struct CellTapeStats {
  long cellsAnalysed = 0;
  int classes = 0;              // distinct pruned programs (the full one included)
  int fullOps = 0;              // opCount of the full program
  double meanOpsUndecided = 0;  // mean opCount over the undecided cells
  double milliseconds = 0;
};

// The pruned programs of a sign grid's cells. Class 0 is the full program: points outside the
// grid use it. Cells that are undecided or next to an undecided one have the program of their
// own analysis; the others that of the largest block around them with no such cell (what the
// coarser levels pruned), or class 0 where nothing was. A program whose choices could not
// remove a tenth of its ops (TapePruner::removableOps) is not analysed: every cell has class 0.
class CellTapes {
 public:
  static CellTapes build(const Program& program, std::span<const double> params,
                         const SignGrid& grid, const CellTapeOptions& opt = {});
  // The class of a point (0 outside the grid box, NaN included).
  int classAt(float x, float y, float z) const {
    const float u = (x - lo_[0]) * inv_[0], v = (y - lo_[1]) * inv_[1], w = (z - lo_[2]) * inv_[2];
    if (!(u >= -kPad && u <= dims_[0] + kPad && v >= -kPad && v <= dims_[1] + kPad && w >= -kPad &&
          w <= dims_[2] + kPad))
      return 0;
    const int i = SignGrid::cellCoord(u, dims_[0]), j = SignGrid::cellCoord(v, dims_[1]),
              k = SignGrid::cellCoord(w, dims_[2]);
    return cellClass_[(static_cast<size_t>(k) * dims_[1] + j) * dims_[0] + i];
  }
  // classAt for n points at once (branch-free, so the loop vectorises).
  void classesAt(const float* xs, const float* ys, const float* zs, int n, int32_t* cls) const;
  const std::vector<Program>& programs() const { return programs_; }
  const std::vector<int>& opCounts() const { return opCounts_; }
  const std::vector<int32_t>& cellClasses() const { return cellClass_; }
  const CellTapeStats& stats() const { return stats_; }
  bool empty() const { return programs_.empty(); }

  // The share of a cell the analysis box grows by on each side (points a little outside the
  // grid still belong to its boundary cells).
  static constexpr float kPad = 1e-3f;

 private:
  int dims_[3] = {0, 0, 0};
  float lo_[3] = {0, 0, 0}, inv_[3] = {1, 1, 1};
  std::vector<int32_t> cellClass_;
  std::vector<Program> programs_;
  std::vector<int> opCounts_;
  CellTapeStats stats_;
};

}  // namespace hfc
