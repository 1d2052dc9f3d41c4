// `frep bench table1 | accuracy | stability` (docs/bench.md): the options of each benchmark
// and the entry points the frep command's table of sub-commands calls.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/backend.h"
#include "gpu/context.h"

namespace frep {

// What every benchmark takes: the output folder, the models' folder, the image size, the
// backends and the GPU context, and whether to draw the charts.
struct BenchCommon {
  std::string outDir;
  std::string assetsDir;  // "" for the assets/ folder of the source tree frep was built from
  std::optional<std::pair<int, int>> size;
  std::vector<Backend> backends{Backend::Gpu, Backend::Cpu};
  gpu::ContextKind context = gpu::ContextKind::Auto;
  bool plot = true;  // run bench/plot/plot_bench.py on the CSV
};

struct Table1Options {
  BenchCommon common;
  std::vector<std::string> models;  // empty: the five of Table 1
  int frames = 30;
  int warmups = 5;
};

struct AccuracyOptions {
  BenchCommon common;
  std::vector<std::string> models;  // empty: the five of Table 1
  int frames = 7;                   // timed frames per configuration (after one warm-up)
  bool quick = false;               // a reduced sweep (two values per knob), for tests
  double margin = 1.25;             // how much faster a config must be to beat the default
};

struct StabilityOptions {
  BenchCommon common;
  std::string casesDir;  // "" for assets/models/stability
  std::vector<std::string> cases;
  std::vector<std::string> methods{"approx", "interval", "analytic", "auto"};
  double timeoutS = 60;
  int frames = 5;        // frames each render times; render_ms is their median
  std::string childExe;  // the frep program the cases run in; "" for this one
};

struct BenchOptions {
  Table1Options table1;
  AccuracyOptions accuracy;
  StabilityOptions stability;
  CLI::App *table1Cmd = nullptr, *accuracyCmd = nullptr, *stabilityCmd = nullptr;
};

CLI::App* addBenchCommand(CLI::App& app, BenchOptions& o);
int runBench(const BenchOptions& o);

int runTable1(const Table1Options& o);
int runAccuracy(const AccuracyOptions& o);
int runStability(const StabilityOptions& o);

}  // namespace frep
