// The per-cell data of the GPU's pruned sign search, one small record per sign-grid cell for a
// 3D integer texture: how far the cell is from any cell the entry search must evaluate in
// (its samples are proven outside: skipped), and, for the guarded shader, which operand of
// each guarded min / max / R-function / Select decides there (TapePruner's sign choices over
// the cell, 2 bits per guard). Built on the CPU from the same sign grid the CPU search uses
// (docs/ray_methods.md, "Tape pruning per cell", GPU part).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "hfc/ir/ir.h"
#include "hfc/methods/sign_grid.h"

namespace hfc {

struct PruneMaskOptions {
  int threads = 0;    // analysis threads; 0 = all cores
  int maxGuards = 0;  // guarded nodes (2 bits each, at most kMaxGuards); 0 = no choice bits
};

class PruneMask {
 public:
  // 32-bit words per cell: [0] the skip distance, [1..3] the choice bits.
  static constexpr int kWords = 4;
  static constexpr int kMaxGuards = 48;

  static PruneMask build(const Program& program, std::span<const double> params,
                         const SignGrid& grid, const PruneMaskOptions& opt = {});

  bool empty() const { return words_.empty(); }
  const int* dims() const { return dims_; }
  const float* lo() const { return lo_; }
  const float* cellSize() const { return cell_; }
  // kWords words per cell, cells in the order of SignGrid::at(i, j, k). Word 0: the Chebyshev
  // distance (in cells, capped at 255) to the nearest cell not proven outside, as
  // SignGrid::distances(Outside): a sample in a cell with distance >= 1 (proven outside, with
  // the grid's margin and a thousandth of a cell around it) is negative and the entry search
  // need not evaluate it; all cells within distance - 1 of it are proven outside too. Words 1..3:
  // guard g's choice in bits 2g..2g+1 of words 1.. (0: both operands, 1: operand a, 2: b, 3: c).
  const std::vector<uint32_t>& words() const { return words_; }
  // The instructions guarded by the choice bits, in bit order (an empty list: no choice bits).
  const std::vector<int>& guards() const { return guards_; }
  // Estimates for --stats: the ops a guarded evaluation runs, averaged over the cells the
  // search evaluates in (not skipped, inside the box); the number of such cells; the distinct
  // choice words among them.
  double meanOps() const { return meanOps_; }
  long evaluatedCells() const { return evaluatedCells_; }
  int distinctChoices() const { return distinctChoices_; }
  int fullOps() const { return fullOps_; }
  double milliseconds() const { return milliseconds_; }

 private:
  int dims_[3] = {0, 0, 0};
  float lo_[3] = {0, 0, 0}, cell_[3] = {1, 1, 1};
  std::vector<uint32_t> words_;
  std::vector<int> guards_;
  double meanOps_ = 0;
  long evaluatedCells_ = 0;
  int distinctChoices_ = 0;
  int fullOps_ = 0;
  double milliseconds_ = 0;
};

}  // namespace hfc
