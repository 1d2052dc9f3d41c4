// `frep bench`: the three benchmark sub-commands and their options (docs/bench.md).
#include <sstream>

#include "app/bench_command.h"
#include "app/options.h"
#include "render/scene_file.h"

namespace frep {

namespace {

std::vector<std::string> splitList(const std::string& v) {
  std::vector<std::string> out;
  std::stringstream s(v);
  std::string item;
  while (std::getline(s, item, ','))
    if (!item.empty()) out.push_back(item);
  if (out.empty()) throw std::invalid_argument("expected a comma-separated list, got '" + v + "'");
  return out;
}

void addCommon(CLI::App& cmd, BenchCommon& c, const std::string& sizeDefault) {
  cmd.add_option("-o,--out", c.outDir, "output folder (created)")->required()->type_name("DIR");
  addParsed(
      cmd, "--size", c.size,
      [](const std::string& v) {
        std::pair<int, int> wh;
        parseSize(v, wh.first, wh.second);
        return wh;
      },
      "image size, e.g. 1920x1080; default: " + sizeDefault)
      ->type_name("WxH");
  addParsed(
      cmd, "--backends", c.backends,
      [](const std::string& v) {
        std::vector<Backend> b;
        for (const std::string& n : splitList(v)) {
          if (n == "gpu")
            b.push_back(Backend::Gpu);
          else if (n == "cpu")
            b.push_back(Backend::Cpu);
          else
            throw std::invalid_argument("expected gpu and/or cpu, got '" + n + "'");
        }
        return b;
      },
      "backends to run, comma-separated; default: gpu,cpu")
      ->type_name("gpu,cpu");
  addContextOption(cmd, c.context);
  cmd.add_option("--assets", c.assetsDir,
                 "the assets folder (models/, scenes/, env/); default: the source tree's")
      ->type_name("DIR");
  cmd.add_flag("!--no-plot", c.plot, "write the tables only, no charts (matplotlib)");
}

void addModels(CLI::App& cmd, std::vector<std::string>& models) {
  addParsed(cmd, "--models", models, splitList,
            "models (names in assets/models or .hf paths), comma-separated; default: the five "
            "of Table 1")
      ->type_name("m1,m2");
}

}  // namespace

CLI::App* addBenchCommand(CLI::App& app, BenchOptions& o) {
  CLI::App* bench = app.add_subcommand(
      "bench",
      "benchmarks: table1 (the paper's Table 1), accuracy (speed against error), "
      "stability (adversarial cases)");
  bench->require_subcommand(1);

  CLI::App* t = bench->add_subcommand(
      "table1", "the paper's Table 1 on this machine: GPU(P) and GPU(S) on each backend");
  addCommon(*t, o.table1.common, "each scene's (256x256)");
  addModels(*t, o.table1.models);
  addInteger(*t, "--frames", o.table1.frames, 1, 100000,
             "timed frames per cell (the median, p10 and p90 of them); default: 30");
  addInteger(*t, "--warmups", o.table1.warmups, 0, 1000, "untimed frames before them; default: 5");
  o.table1Cmd = t;

  CLI::App* a = bench->add_subcommand(
      "accuracy",
      "each model x method x backend with the method's knobs swept: ms per frame "
      "against the error from the double-precision reference");
  addCommon(*a, o.accuracy.common, "128x128");
  addModels(*a, o.accuracy.models);
  addInteger(*a, "--frames", o.accuracy.frames, 1, 1000,
             "timed frames per configuration (after one warm-up); default: 7");
  addNumber(*a, "--margin", o.accuracy.margin, 1, 100,
            "the verdict counts the default as beaten only by a configuration at most as "
            "wrong and more than this factor faster (the timing noise); default: 1.25");
  a->add_flag("--quick", o.accuracy.quick, "a reduced sweep (two values per knob)");
  o.accuracyCmd = a;

  CLI::App* s = bench->add_subcommand(
      "stability",
      "every case of the stability suite with each method on each backend, in a "
      "child process with a time limit, against the reference");
  addCommon(*s, o.stability.common, "128x128");
  s->add_option("--cases-dir", o.stability.casesDir,
                "folder of NAME.hf + NAME.scene cases; default: assets/models/stability")
      ->type_name("DIR");
  addParsed(*s, "--cases", o.stability.cases, splitList,
            "only these cases, comma-separated; default: every NAME.hf in the folder")
      ->type_name("c1,c2");
  addParsed(*s, "--methods", o.stability.methods, splitList,
            "methods, comma-separated; default: approx,interval,analytic,auto")
      ->type_name("m1,m2");
  addNumber(*s, "--timeout", o.stability.timeoutS, 0.001, 86400,
            "seconds each render (the reference included) may take; default: 60");
  addInteger(*s, "--frames", o.stability.frames, 1, 1000,
             "frames each render times (the first, with the GPU's shader compile, included); "
             "render_ms is their median; default: 5");
  s->add_option("--frep", o.stability.childExe,
                "the frep program the renders run in; default: this one")
      ->type_name("FILE");
  o.stabilityCmd = s;
  return bench;
}

int runBench(const BenchOptions& o) {
  if (o.table1Cmd->parsed()) return runTable1(o.table1);
  if (o.accuracyCmd->parsed()) return runAccuracy(o.accuracy);
  if (o.stabilityCmd->parsed()) return runStability(o.stability);
  throw UsageError("expected table1, accuracy or stability");
}

}  // namespace frep
