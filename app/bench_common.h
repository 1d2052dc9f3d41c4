// What the three benchmarks share: where the models are, how a model's job is prepared at the
// benchmark's size, the output folder, and the charts' script.
#pragma once

#include <string>
#include <vector>

#include "app/bench_command.h"
#include "app/render_job.h"

namespace frep {

// The five models of the paper's Table 1, in its order.
const std::vector<std::string>& table1Models();

// common.assetsDir, else the assets/ folder of the source tree this frep was built from.
std::string assetsDir(const BenchCommon& common);

// ASSETS/models/NAME.hf (NAME may also be a path to a .hf file). Throws UsageError when the
// file does not exist.
std::string modelFile(const BenchCommon& common, const std::string& name);

// The model's job (its scene file from assets/scenes, the benchmark's --size); diagnostics go
// to stderr. Throws AppError.
RenderJob benchJob(const BenchCommon& common, const std::string& model);

// Creates the output folder; throws AppError.
void makeOutDir(const std::string& dir);

// Runs bench/plot/plot_bench.py KIND CSV OUTDIR (python3 with matplotlib) when common.plot is
// set; a failure is a warning on stderr, since the tables stand without the charts. Returns
// whether the charts were drawn.
bool drawCharts(const BenchCommon& common, const std::string& kind, const std::string& csv,
                const std::string& outDir);

std::string backendList(const std::vector<Backend>& backends);  // "gpu,cpu"

}  // namespace frep
