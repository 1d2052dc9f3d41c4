// cpu_render_bench: the CPU renderer on the benchmark models without the frep command:
// per model the median frame time over --frames renders (the first frame included, as
// `frep render --frames`), fps, hit share, and the process's peak memory (ru_maxrss).
//   cpu_render_bench [--size N] [--frames N] [--threads N] [--reference] [model ...]
// Models are names in assets/models (default: the five Table 1 models) or .hf paths.
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cpu/cpu_renderer.h"
#include "hfc/compile.h"
#include "render/scene_file.h"

namespace {

double hitShare(const frep::Frame& f) {
  double n = 0;
  for (float h : f.hit) n += h;
  return f.pixels() ? n / f.pixels() : 0.0;
}

double processCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

long peakRssKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;  // kilobytes on Linux
}

int usage() {
  std::fprintf(stderr,
               "usage: cpu_render_bench [--size N] [--frames N] [--threads N] [--reference] "
               "[model ...]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int size = 256, frames = 10;
  frep::CpuOptions opts;
  std::vector<std::string> models;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&]() -> int { return i + 1 < argc ? std::atoi(argv[++i]) : -1; };
    if (a == "--size")
      size = next();
    else if (a == "--frames")
      frames = next();
    else if (a == "--threads")
      opts.threads = next();
    else if (a == "--reference")
      opts.reference = true;
    else if (a.rfind("--", 0) == 0)
      return usage();
    else
      models.push_back(a);
  }
  if (size <= 0 || frames <= 0 || opts.threads < 0) return usage();
  if (models.empty()) models = {"cup", "metamorphosis", "fractal", "noise_csg", "shikki"};

  // cpu_ms: CPU time of all threads per frame (median); on a busy machine cpu_ms / threads
  // is a better guide than the wall clock.
  std::printf("%-14s %9s %9s %9s %8s %9s\n", "model", "median_ms", "fps", "cpu_ms", "hit_%",
              "rss_MB");
  std::string device;
  for (const std::string& name : models) {
    std::string path = name.find(".hf") != std::string::npos
                           ? name
                           : std::string(FREP_ASSETS_DIR) + "/models/" + name + ".hf";
    hfc::CompiledModel m = hfc::compileFile(path);
    if (!m.ok) {
      for (const auto& d : m.diagnostics) std::fputs(hfc::formatDiagnostic(d).c_str(), stderr);
      return 1;
    }
    frep::Scene scene;
    std::string scenePath = frep::findSceneFor(path);
    if (!scenePath.empty()) scene = frep::loadSceneFile(scenePath);
    if (name == "metamorphosis" && scene.params.empty()) scene.params = {0.5};
    scene.width = scene.height = size;
    auto renderer = frep::makeCpuRenderer(m.program, opts);
    std::vector<double> ms, cpu;
    frep::Frame frame;
    frep::RenderInfo info;
    for (int f = 0; f < frames; ++f) {
      double c0 = processCpuMs();
      frame = renderer->render(scene, info);
      cpu.push_back(processCpuMs() - c0);
      ms.push_back(info.milliseconds);
    }
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      size_t n = v.size();
      return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    };
    const double wall = median(ms);
    std::printf("%-14s %9.2f %9.2f %9.2f %8.2f %9.1f\n", name.c_str(), wall, 1000.0 / wall,
                median(cpu), 100.0 * hitShare(frame), peakRssKb() / 1024.0);
    device = info.device;
  }
  std::printf("size=%dx%d frames=%d device=%s\n", size, size, frames, device.c_str());
  return 0;
}
