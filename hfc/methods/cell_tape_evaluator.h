// The batch evaluator over cell tapes (cell_tapes.h): each point runs the pruned program of
// its cell. Points are grouped by class (a counting sort), each group evaluated with its
// class's own BatchEvaluator (made on first use) and the results scattered back (or, where
// each class is already one run of the input, evaluated in place). Counts the
// points and the ops the pruned tapes ran (TapePruner::opCount per point). One per thread.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "hfc/methods/cell_tapes.h"

namespace hfc {

class BatchEvaluator;

class CellTapeEvaluator {
 public:
  explicit CellTapeEvaluator(const CellTapes& tapes);
  ~CellTapeEvaluator();
  void setParams(std::span<const float> params);
  void eval(const float* xs, const float* ys, const float* zs, float* out, int n);
  void evalGrad(const float* xs, const float* ys, const float* zs, float* out, float* gx, float* gy,
                float* gz, int n);
  bool loopCapHit() const;
  void resetLoopCap();
  const CellTapes& tapes() const { return tapes_; }
  long points() const { return points_; }
  long ops() const { return ops_; }
  // Instructions the tapes ran: all (value tapes for eval, gradient tapes for evalGrad), and
  // those of evalGrad's points alone (ops() counts those points at their value tapes'
  // length, as the pruning figures do).
  long instructions() const { return instructions_; }
  long gradientInstructions() const { return gradientInstructions_; }
  void resetCounts() { points_ = ops_ = instructions_ = gradientInstructions_ = 0; }

 private:
  BatchEvaluator& evaluator(int cls);
  // Groups the points by class: groups_ holds the (class, first, count) runs; inPlace_ when
  // each class is one run of the input already, else order_ holds the point indices class by
  // class (the runs index it).
  void group(const float* xs, const float* ys, const float* zs, int n);
  void noteCap(int cls);

  const CellTapes& tapes_;
  std::vector<float> params_;
  std::vector<std::unique_ptr<BatchEvaluator>> evals_;
  std::vector<int> cls_, order_, counts_, touched_;
  struct Group {
    int cls, first, count;
  };
  std::vector<Group> groups_;
  std::vector<float> gx_, gy_, gz_, go_[4];
  // The classes whose evaluator stopped at a loop cap since the last reset (checked per run,
  // so that neither query walks every class's evaluator).
  std::vector<int> capped_;
  bool inPlace_ = false;
  long points_ = 0, ops_ = 0, instructions_ = 0, gradientInstructions_ = 0;
};

}  // namespace hfc
