// PruneMask (prune_mask.h): the skip distances copied from the sign grid, the guards chosen
// among the prunable nodes by the ops their choices remove, and one interval analysis
// (TapePruner::choose on the full program) per cell the search evaluates in.
#include "hfc/methods/prune_mask.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <thread>

#include "hfc/methods/cell_tapes.h"

namespace hfc {

namespace {

// The ops (TapePruner::opCount's kind) reachable from v: what dropping that operand may save.
int coneOps(const Program& p, ValueId v) {
  std::vector<uint8_t> seen(p.code.size(), 0);
  std::vector<ValueId> stack{v};
  int n = 0;
  while (!stack.empty()) {
    const ValueId u = stack.back();
    stack.pop_back();
    if (u < 0 || u >= static_cast<ValueId>(p.code.size()) || seen[u]) continue;
    seen[u] = 1;
    const Instr& in = p.code[u];
    const OpInfo& info = opInfo(in.op);
    if (info.kind == OpKind::Pure && info.arity > 0 && in.op != Op::ZeroSetHint) ++n;
    const int ar = in.op == Op::ZeroSetHint ? 1 : info.arity;
    if (ar > 0) stack.push_back(in.a);
    if (ar > 1) stack.push_back(in.b);
    if (ar > 2) stack.push_back(in.c);
  }
  return n;
}

}  // namespace

PruneMask PruneMask::build(const Program& program, std::span<const double> params,
                           const SignGrid& grid, const PruneMaskOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  PruneMask m;
  if (grid.empty()) return m;
  const int* d = grid.dims();
  for (int a = 0; a < 3; ++a) {
    m.dims_[a] = d[a];
    m.lo_[a] = grid.lo()[a];
    m.cell_[a] = grid.cellSize()[a];
  }
  const size_t count = static_cast<size_t>(d[0]) * d[1] * d[2];
  m.words_.assign(count * kWords, 0);
  const uint8_t* dist = grid.distances(CellSign::Outside);
  std::vector<size_t> evaluated;  // the cells the search evaluates in
  for (size_t c = 0; c < count; ++c) {
    m.words_[c * kWords] = dist[c];
    if (dist[c] < 1) evaluated.push_back(c);
  }
  m.evaluatedCells_ = static_cast<long>(evaluated.size());
  m.fullOps_ = evaluationOps(program);
  m.meanOps_ = m.fullOps_;
  m.distinctChoices_ = 1;

  const int maxGuards = std::min(opt.maxGuards, kMaxGuards);
  if (maxGuards <= 0 || evaluated.empty()) {
    m.milliseconds_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return m;
  }
  const TapePruner pruner(program, true);
  const int np = pruner.prunableCount();
  const std::vector<int>& prunable = pruner.prunableInstructions();
  if (np == 0) {
    m.milliseconds_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return m;
  }

  // Every prunable node's choice in every evaluated cell.
  std::vector<uint8_t> choice(evaluated.size() * np, 0);
  std::vector<double> pv(params.begin(), params.end());
  if (pv.empty()) pv.push_back(0.0);
  const int threads = opt.threads > 0
                          ? opt.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t q; (q = next.fetch_add(1)) < evaluated.size();) {
      const size_t c = evaluated[q];
      const int idx[3] = {static_cast<int>(c % d[0]), static_cast<int>(c / d[0] % d[1]),
                          static_cast<int>(c / (static_cast<size_t>(d[0]) * d[1]))};
      Interval box[3];
      for (int a = 0; a < 3; ++a) {
        const double lo = grid.lo()[a], size = grid.cellSize()[a];
        box[a] = {lo + (idx[a] - CellTapes::kPad) * size,
                  lo + (idx[a] + 1 + CellTapes::kPad) * size};
      }
      pruner.choose(box, pv, &choice[q * np]);
    }
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();

  // Guards: the nodes whose choices would remove the most ops over the evaluated cells (the
  // dropped operand's cone, an upper bound), kept in instruction order.
  std::vector<std::pair<double, int>> gain(np);
  for (int k = 0; k < np; ++k) {
    const Instr& in = program.code[prunable[k]];
    long uses[4] = {0, 0, 0, 0};
    for (size_t q = 0; q < evaluated.size(); ++q) ++uses[choice[q * np + k] & 3];
    // a survives (1): b is dropped; b survives (2): a (or, for a Select, c) is dropped
    const double saved =
        in.op == Op::Select
            ? double(uses[2]) * coneOps(program, in.c) + double(uses[3]) * coneOps(program, in.b)
            : double(uses[1]) * coneOps(program, in.b) + double(uses[2]) * coneOps(program, in.a);
    gain[k] = {saved, k};
  }
  std::sort(gain.begin(), gain.end(), [](const auto& x, const auto& y) {
    return x.first != y.first ? x.first > y.first : x.second < y.second;
  });
  std::vector<int> picked;
  for (int k = 0; k < np && static_cast<int>(picked.size()) < maxGuards; ++k)
    if (gain[k].first > 0) picked.push_back(gain[k].second);
  std::sort(picked.begin(), picked.end());
  for (int k : picked) m.guards_.push_back(prunable[k]);

  // The choice words, and the ops of each distinct choice (the pruned program's opCount).
  std::map<std::vector<uint32_t>, int> opsOf;
  std::vector<uint8_t> only(np);
  double opsSum = 0;
  for (size_t q = 0; q < evaluated.size(); ++q) {
    uint32_t* w = &m.words_[evaluated[q] * kWords];
    std::fill(only.begin(), only.end(), 0);
    for (size_t g = 0; g < picked.size(); ++g) {
      const uint8_t ch = choice[q * np + picked[g]] & 3;
      only[picked[g]] = ch;
      w[1 + g / 16] |= static_cast<uint32_t>(ch) << (2 * (g % 16));
    }
    std::vector<uint32_t> key(w + 1, w + kWords);
    auto it = opsOf.find(key);
    if (it == opsOf.end())
      it = opsOf.emplace(key, TapePruner::opCount(pruner.prune(only.data()))).first;
    opsSum += it->second;
  }
  m.meanOps_ = opsSum / static_cast<double>(evaluated.size());
  m.distinctChoices_ = static_cast<int>(opsOf.size());
  m.milliseconds_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return m;
}

}  // namespace hfc
