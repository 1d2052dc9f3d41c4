// prune_limit: how far cell pruning could go on a model if its cells shrank to points. It
// builds the sign grid and the cell tapes as the CPU renderer does for the scene, and at
// random points of the grid's undecided cells (where the sign search evaluates) compares the
// ops of the point's cell tape with what TapePruner leaves of that tape when it chooses over
// the point itself: the limit of ever finer cells under the same rules (exact choices, and
// sign choices where only the sign matters). Both for the sign tapes (the search's) and the
// exact ones (the refinement's). Uniform over undecided cells, not weighted like a frame's
// samples. Not a test.
//
//   prune_limit MODEL [--scene FILE] [--points N] [--seed N]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"
#include "hfc/methods/cell_tapes.h"
#include "hfc/methods/sign_grid.h"
#include "render/scene_file.h"

namespace {

struct Options {
  std::string model, scene;
  int points = 2000;
  unsigned seed = 1;
};

int usage() {
  std::fprintf(stderr, "usage: prune_limit MODEL [--scene FILE] [--points N] [--seed N]\n");
  return 2;
}

struct Mean {
  double sum = 0;
  long n = 0;
  void add(double v) { sum += v, ++n; }
  double value() const { return n ? sum / n : 0; }
};

// The cell tapes of one kind and, made on first use, a pruner per class for the point limit.
struct TapesAndPruners {
  hfc::CellTapes tapes;
  bool signChoices;
  std::map<int, std::unique_ptr<hfc::TapePruner>> pruners;

  int pointOps(int cls, const hfc::Interval box[3], std::span<const double> params) {
    auto& pr = pruners[cls];
    if (!pr) pr = std::make_unique<hfc::TapePruner>(tapes.programs()[cls], signChoices);
    std::vector<uint8_t> choice(pr->prunableCount(), 0);
    pr->choose(box, params, choice.data());
    return hfc::TapePruner::opCount(pr->prune(choice.data()));
  }
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    auto next = [&] { return i + 1 < argc ? argv[++i] : ""; };
    if (!std::strcmp(argv[i], "--scene"))
      o.scene = next();
    else if (!std::strcmp(argv[i], "--points"))
      o.points = std::max(1, std::atoi(next()));
    else if (!std::strcmp(argv[i], "--seed"))
      o.seed = static_cast<unsigned>(std::atoi(next()));
    else if (argv[i][0] == '-' || !o.model.empty())
      return usage();
    else
      o.model = argv[i];
  }
  if (o.model.empty()) return usage();
  hfc::CompiledModel cm = hfc::compileFile(o.model);
  if (!cm.ok) {
    for (const auto& d : cm.diagnostics)
      std::fprintf(stderr, "%s", hfc::formatDiagnostic(d).c_str());
    return 1;
  }
  frep::Scene scene = o.scene.empty() ? frep::Scene{} : frep::loadSceneFile(o.scene);
  std::vector<double> params(std::max(cm.program.aDim, 0), 0.0);
  for (size_t k = 0; k < params.size() && k < scene.params.size(); ++k) params[k] = scene.params[k];

  const double lo[3] = {scene.boxMin[0], scene.boxMin[1], scene.boxMin[2]};
  const double hi[3] = {scene.boxMax[0], scene.boxMax[1], scene.boxMax[2]};
  hfc::SignGridOptions gopt;
  gopt.resolution = scene.method.signGrid;
  const hfc::SignGrid grid = hfc::SignGrid::build(cm.program, params, lo, hi, gopt);
  const int* dims = grid.dims();
  std::vector<size_t> undecided;
  for (size_t c = 0; c < static_cast<size_t>(dims[0]) * dims[1] * dims[2]; ++c)
    if (grid.atIndex(c) == hfc::CellSign::Unknown) undecided.push_back(c);
  if (undecided.empty()) {
    std::fprintf(stderr, "no undecided cell in the box\n");
    return 1;
  }
  TapesAndPruners kinds[2] = {
      {hfc::CellTapes::build(cm.program, params, grid, {0, true}), true, {}},
      {hfc::CellTapes::build(cm.program, params, grid, {0, false}), false, {}}};
  std::mt19937 rng(o.seed);
  std::uniform_int_distribution<size_t> pickCell(0, undecided.size() - 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Mean cell[2], point[2];
  for (int s = 0; s < o.points; ++s) {
    const size_t c = undecided[pickCell(rng)];
    const size_t idx[3] = {c % dims[0], (c / dims[0]) % dims[1],
                           c / (static_cast<size_t>(dims[0]) * dims[1])};
    float p[3];
    hfc::Interval pt[3];
    for (int a = 0; a < 3; ++a) {
      const double w = (hi[a] - lo[a]) / dims[a];
      p[a] = static_cast<float>(lo[a] + (idx[a] + u(rng)) * w);
      pt[a] = {p[a], p[a]};
    }
    for (int k = 0; k < 2; ++k) {
      const int cls = kinds[k].tapes.classAt(p[0], p[1], p[2]);
      cell[k].add(kinds[k].tapes.opCounts()[cls]);
      point[k].add(kinds[k].pointOps(cls, pt, params));
    }
  }
  const int full = hfc::evaluationOps(cm.program);
  std::printf("%s: full tape %d ops; grid %dx%dx%d, %zu cells undecided; %d points in them\n",
              o.model.c_str(), full, dims[0], dims[1], dims[2], undecided.size(), o.points);
  const char* names[2] = {"sign tapes (search):      ", "exact tapes (refinement):"};
  for (int k = 0; k < 2; ++k)
    std::printf("  %s cell %.1f ops/point (%.1fx fewer), point %.1f (%.1fx)\n", names[k],
                cell[k].value(), full / cell[k].value(), point[k].value(), full / point[k].value());
  return 0;
}
