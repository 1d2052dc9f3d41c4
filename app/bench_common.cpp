// Model lookup, job preparation and the chart script's invocation for the benchmarks.
#include "app/bench_common.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "app/app_error.h"
#include "app/bench_child.h"
#include "app/options.h"

#ifndef FREP_SOURCE_DIR
#define FREP_SOURCE_DIR "."
#endif

namespace frep {

namespace fs = std::filesystem;

const std::vector<std::string>& table1Models() {
  static const std::vector<std::string> m{"cup", "metamorphosis", "fractal", "noise_csg", "shikki"};
  return m;
}

std::string assetsDir(const BenchCommon& common) {
  return common.assetsDir.empty() ? std::string(FREP_SOURCE_DIR) + "/assets" : common.assetsDir;
}

std::string modelFile(const BenchCommon& common, const std::string& name) {
  fs::path p = name.find('/') != std::string::npos || fs::path(name).extension() == ".hf"
                   ? fs::path(name)
                   : fs::path(assetsDir(common)) / "models" / (name + ".hf");
  if (!fs::is_regular_file(p)) throw UsageError("no model '" + name + "' (" + p.string() + ")");
  return p.string();
}

RenderJob benchJob(const BenchCommon& common, const std::string& model) {
  JobOptions jo;
  jo.modelPath = modelFile(common, model);
  jo.size = common.size;
  return prepareJob(jo);
}

void makeOutDir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw AppError("cannot create folder '" + dir + "': " + ec.message());
}

bool drawCharts(const BenchCommon& common, const std::string& kind, const std::string& csv,
                const std::string& outDir) {
  if (!common.plot) return false;
  std::string script = std::string(FREP_SOURCE_DIR) + "/bench/plot/plot_bench.py";
  std::string log = (fs::path(outDir) / (kind + "_plot.log")).string();
  // The first interpreter that has matplotlib: FREP_PYTHON, python3 on PATH, then Debian's
  // /usr/bin/python3 (python3-matplotlib belongs to it, and a python3 earlier on PATH, a
  // virtual environment or pyenv, may not see it).
  std::vector<std::string> candidates{"python3", "/usr/bin/python3"};
  if (const char* p = std::getenv("FREP_PYTHON")) candidates.insert(candidates.begin(), p);
  std::string python = "python3";
  for (const std::string& p : candidates)
    if (runChild({p, "-c", "import matplotlib"}, 60, log).ok()) {
      python = p;
      break;
    }
  ChildResult r = runChild({python, script, kind, csv, outDir}, 600, log);
  if (!r.ok()) {
    std::cerr << "frep: warning: the charts were not drawn (" << describeEnd(r) << "; see " << log
              << "): " << r.output.substr(r.output.size() > 400 ? r.output.size() - 400 : 0)
              << "\n";
    return false;
  }
  fs::remove(log);
  std::cout << r.output;
  return true;
}

std::string backendList(const std::vector<Backend>& backends) {
  std::string s;
  for (Backend b : backends) s += (s.empty() ? "" : ",") + std::string(backendName(b));
  return s;
}

}  // namespace frep
