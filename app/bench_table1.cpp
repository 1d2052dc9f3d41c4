// `frep bench table1`: the paper's Table 1 regenerated. Per model and backend one renderer
// draws the model's scene as it is (GPU(P): primary rays) and with the secondary rays
// (GPU(S): shadows, one reflection and one refraction bounce in the textured box), each cell
// the median, p10 and p90 of N frames after the warm-ups, beside the paper's figure.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include "app/bench_common.h"
#include "app/bench_device.h"
#include "app/bench_output.h"
#include "app/bench_stats.h"
#include "render/scene_file.h"

namespace frep {

namespace {

// The paper's Table 1 (fps at 256x256): GPU(P), GPU(S), CPU. Shikki's CPU figure is "<0.01".
struct PaperRow {
  double gpuP, gpuS, cpu;
};
const std::map<std::string, PaperRow>& paperTable() {
  static const std::map<std::string, PaperRow> t{{"cup", {120, 60, 0.41}},
                                                 {"metamorphosis", {30, 20, 0.3}},
                                                 {"fractal", {17, 8, 0.12}},
                                                 {"noise_csg", {60, 30, 0.35}},
                                                 {"shikki", {4, 3, 0.01}}};
  return t;
}

// The GPU(S) mode's settings on top of the model's scene.
Scene secondaryScene(const Scene& primary, const std::string& assets) {
  Scene s = primary;
  applySceneSetting(s, "shadows", "");
  applySceneSetting(s, "reflection_depth", "1");
  applySceneSetting(s, "refraction_depth", "1");
  applySceneSetting(s, "material.reflectivity", "0.25");
  applySceneSetting(s, "material.transparency", "0.25");
  applySceneSetting(s, "material.ior", "1.5");
  applySceneSetting(s, "environment", "env/box", assets);
  return s;
}

Cell paperFps(const std::string& model, Backend b, bool secondary) {
  auto it = paperTable().find(model);
  if (it == paperTable().end()) return {};
  if (b == Backend::Gpu) return secondary ? it->second.gpuS : it->second.gpuP;
  if (!secondary) return it->second.cpu;
  return {};  // the paper's CPU column is primary rays only
}

double hitPercent(const Frame& f) {
  double n = 0;
  for (float h : f.hit) n += h > 0.5f;
  return f.pixels() ? 100.0 * n / double(f.pixels()) : 0;
}

}  // namespace

int runTable1(const Table1Options& o) {
  const BenchCommon& c = o.common;
  makeOutDir(c.outDir);
  const std::vector<std::string>& models = o.models.empty() ? table1Models() : o.models;
  Table t;
  t.columns = {"model",     "backend",   "mode",   "method",  "frames",
               "median_ms", "p10_ms",    "p90_ms", "fps",     "fps_p10",
               "fps_p90",   "paper_fps", "ratio",  "hit_pct", "status"};
  DeviceLines lines;
  int width = 0, height = 0, failures = 0;
  for (const std::string& model : models) {
    RenderJob job = benchJob(c, model);
    width = job.scene.width, height = job.scene.height;
    for (Backend b : c.backends) {
      BackendChoice choice;
      choice.backend = b;
      choice.context = c.context;
      std::unique_ptr<Renderer> renderer;
      std::string startError;
      try {
        ActiveRenderer a = startRenderer(job, choice);  // the first frame: one warm-up
        renderer = std::move(a.renderer);
        (b == Backend::Gpu ? lines.gpu : lines.cpu) = a.info.device;
      } catch (const std::exception& e) {
        startError = e.what();
      }
      for (bool secondary : {false, true}) {
        const char* mode = secondary ? "S" : "P";
        Cell paper = paperFps(model, b, secondary);
        std::cout << model << " " << backendName(b) << " " << mode << ": " << std::flush;
        if (!renderer) {
          ++failures;
          std::cout << startError << "\n";
          t.add({model,
                 backendName(b),
                 mode,
                 methodName(job.scene.method.method),
                 0LL,
                 {},
                 {},
                 {},
                 {},
                 {},
                 {},
                 paper,
                 {},
                 {},
                 "error: " + startError});
          continue;
        }
        Scene scene = secondary ? secondaryScene(job.scene, assetsDir(c)) : job.scene;
        try {
          int warm = secondary ? o.warmups : std::max(o.warmups - 1, 0);
          Timing tm = timeFrames(*renderer, scene, warm, o.frames);
          Spread s = spreadOf(tm.ms);
          double fps = 1000.0 / s.median;
          Cell ratio;
          if (const double* p = std::get_if<double>(&paper)) ratio = fps / *p;
          std::cout << s.median << " ms (" << fps << " fps)\n";
          t.add({model, backendName(b), mode, tm.info.methodUsed, (long long)o.frames, s.median,
                 s.p10, s.p90, fps, 1000.0 / s.p90, 1000.0 / s.p10, paper, ratio,
                 hitPercent(tm.last), "ok"});
        } catch (const std::exception& e) {
          ++failures;
          std::cout << e.what() << "\n";
          t.add({model,
                 backendName(b),
                 mode,
                 methodName(scene.method.method),
                 0LL,
                 {},
                 {},
                 {},
                 {},
                 {},
                 {},
                 paper,
                 {},
                 {},
                 std::string("error: ") + e.what()});
        }
      }
    }
  }
  DeviceStamp stamp = makeDeviceStamp(lines, width, height);
  stamp.set("frames", std::to_string(o.frames) + " timed after " + std::to_string(o.warmups) +
                          " warm-up frames");
  TableText text;
  text.title = "Table 1 regenerated";
  text.notes =
      "Mode P: primary rays (the paper's GPU(P)); mode S: with shadows, one reflection and one "
      "refraction bounce in the textured box (GPU(S)). paper_fps: the paper's GPU(P), GPU(S) "
      "and CPU columns (two GeForce 7900 in SLI; a Pentium 4 at 3.2 GHz; 256x256; shikki's CPU "
      "figure is \"<0.01\"); ratio = fps / paper_fps. Each row is the median of the timed "
      "frames; fps_p10 comes from p90_ms and fps_p90 from p10_ms. Columns: docs/bench.md.";
  writeTableFiles(t, stamp, text, c.outDir, "table1");
  std::string csv = (std::filesystem::path(c.outDir) / "table1.csv").string();
  drawCharts(c, "table1", csv, c.outDir);
  std::cout << "wrote " << c.outDir << "/table1.{md,csv,json}\n";
  return failures ? 1 : 0;
}

}  // namespace frep
