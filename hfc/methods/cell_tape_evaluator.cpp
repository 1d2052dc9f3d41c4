// CellTapeEvaluator (cell_tape_evaluator.h): the class of every point, a counting sort into
// runs, a gather per run, the run's tape, a scatter.
#include "hfc/methods/cell_tape_evaluator.h"

#include <algorithm>

#include "hfc/batch/batch_evaluator.h"

namespace hfc {

CellTapeEvaluator::CellTapeEvaluator(const CellTapes& tapes) : tapes_(tapes) {
  evals_.resize(tapes.programs().size());
  counts_.assign(tapes.programs().size(), 0);
}

CellTapeEvaluator::~CellTapeEvaluator() = default;

void CellTapeEvaluator::setParams(std::span<const float> params) {
  params_.assign(params.begin(), params.end());
  for (auto& e : evals_)
    if (e) e->setParams(params_);
}

BatchEvaluator& CellTapeEvaluator::evaluator(int cls) {
  auto& e = evals_[cls];
  if (!e) {
    e = std::make_unique<BatchEvaluator>(tapes_.programs()[cls]);
    e->setParams(params_);
  }
  return *e;
}

bool CellTapeEvaluator::loopCapHit() const { return !capped_.empty(); }

void CellTapeEvaluator::resetLoopCap() {
  for (int c : capped_) evals_[c]->resetLoopCap();
  capped_.clear();
}

void CellTapeEvaluator::noteCap(int cls) {
  if (evals_[cls]->loopCapHit() && std::find(capped_.begin(), capped_.end(), cls) == capped_.end())
    capped_.push_back(cls);
}

void CellTapeEvaluator::group(const float* xs, const float* ys, const float* zs, int n) {
  cls_.resize(n);
  tapes_.classesAt(xs, ys, zs, n, cls_.data());
  groups_.clear();
  points_ += n;
  // Runs of one class first: points come lane by lane along their rays, so a class is often
  // one run, and then the runs are the groups, evaluated in place. The runs are found by
  // comparing neighbours only; a class is counted once per run, not once per point.
  for (int i = 0; i < n; ++i)
    if (i == 0 || cls_[i] != cls_[i - 1]) groups_.push_back({cls_[i], i, 0});
  for (size_t g = 0; g < groups_.size(); ++g)
    groups_[g].count = (g + 1 < groups_.size() ? groups_[g + 1].first : n) - groups_[g].first;
  inPlace_ = true;
  for (const Group& g : groups_) inPlace_ &= counts_[g.cls]++ == 0;
  for (const Group& g : groups_) counts_[g.cls] = 0;
  if (!inPlace_) {
    // A class in several runs: a counting sort gathers each class's points (order_).
    groups_.clear();
    touched_.clear();
    for (int i = 0; i < n; ++i)
      if (counts_[cls_[i]]++ == 0) touched_.push_back(cls_[i]);
    int first = 0;
    for (int c : touched_) {
      groups_.push_back({c, first, 0});
      first += counts_[c];
      counts_[c] = groups_.size() - 1;  // now: the group index of the class
    }
    order_.resize(n);
    for (int i = 0; i < n; ++i) {
      Group& g = groups_[counts_[cls_[i]]];
      order_[g.first + g.count++] = i;
    }
    for (int c : touched_) counts_[c] = 0;
  }
  for (const Group& g : groups_) ops_ += static_cast<long>(g.count) * tapes_.opCounts()[g.cls];
}

void CellTapeEvaluator::eval(const float* xs, const float* ys, const float* zs, float* out, int n) {
  if (n <= 0) return;
  group(xs, ys, zs, n);
  for (const Group& g : groups_)
    instructions_ += static_cast<long>(g.count) * evaluator(g.cls).valueInstructions();
  if (inPlace_) {
    for (const Group& g : groups_) {
      evaluator(g.cls).eval(xs + g.first, ys + g.first, zs + g.first, out + g.first, g.count);
      noteCap(g.cls);
    }
    return;
  }
  gx_.resize(n), gy_.resize(n), gz_.resize(n), go_[0].resize(n);
  for (int i = 0; i < n; ++i) {
    const int k = order_[i];
    gx_[i] = xs[k], gy_[i] = ys[k], gz_[i] = zs[k];
  }
  for (const Group& g : groups_) {
    evaluator(g.cls).eval(&gx_[g.first], &gy_[g.first], &gz_[g.first], &go_[0][g.first], g.count);
    noteCap(g.cls);
  }
  for (int i = 0; i < n; ++i) out[order_[i]] = go_[0][i];
}

void CellTapeEvaluator::evalGrad(const float* xs, const float* ys, const float* zs, float* out,
                                 float* gx, float* gy, float* gz, int n) {
  if (n <= 0) return;
  group(xs, ys, zs, n);
  const long before = gradientInstructions_;
  for (const Group& g : groups_)
    gradientInstructions_ += static_cast<long>(g.count) * evaluator(g.cls).gradientInstructions();
  instructions_ += gradientInstructions_ - before;
  if (inPlace_) {
    for (const Group& g : groups_) {
      const int f = g.first;
      evaluator(g.cls).evalGrad(xs + f, ys + f, zs + f, out + f, gx + f, gy + f, gz + f, g.count);
      noteCap(g.cls);
    }
    return;
  }
  gx_.resize(n), gy_.resize(n), gz_.resize(n);
  for (auto& v : go_) v.resize(n);
  for (int i = 0; i < n; ++i) {
    const int k = order_[i];
    gx_[i] = xs[k], gy_[i] = ys[k], gz_[i] = zs[k];
  }
  for (const Group& g : groups_) {
    evaluator(g.cls).evalGrad(&gx_[g.first], &gy_[g.first], &gz_[g.first], &go_[0][g.first],
                              &go_[1][g.first], &go_[2][g.first], &go_[3][g.first], g.count);
    noteCap(g.cls);
  }
  for (int i = 0; i < n; ++i) {
    const int k = order_[i];
    out[k] = go_[0][i], gx[k] = go_[1][i], gy[k] = go_[2][i], gz[k] = go_[3][i];
  }
}

}  // namespace hfc
