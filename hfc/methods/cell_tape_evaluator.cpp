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
  order_.resize(n);
  touched_.clear();
  for (int i = 0; i < n; ++i) {
    const int c = tapes_.classAt(xs[i], ys[i], zs[i]);
    cls_[i] = c;
    if (counts_[c]++ == 0) touched_.push_back(c);
  }
  groups_.clear();
  int first = 0;
  for (int c : touched_) {
    groups_.push_back({c, first, 0});
    first += counts_[c];
    counts_[c] = groups_.size() - 1;  // now: the group index of the class
  }
  for (int i = 0; i < n; ++i) {
    Group& g = groups_[counts_[cls_[i]]];
    order_[g.first + g.count++] = i;
  }
  for (int c : touched_) counts_[c] = 0;
  points_ += n;
  for (const Group& g : groups_) ops_ += static_cast<long>(g.count) * tapes_.opCounts()[g.cls];
}

void CellTapeEvaluator::eval(const float* xs, const float* ys, const float* zs, float* out, int n) {
  if (n <= 0) return;
  group(xs, ys, zs, n);
  if (groups_.size() == 1) {
    evaluator(groups_[0].cls).eval(xs, ys, zs, out, n);
    noteCap(groups_[0].cls);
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
  if (groups_.size() == 1) {
    evaluator(groups_[0].cls).evalGrad(xs, ys, zs, out, gx, gy, gz, n);
    noteCap(groups_[0].cls);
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
