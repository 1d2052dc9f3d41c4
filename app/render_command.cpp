// `frep render`: compile, pick a backend, render (N frames with --frames), write PNG or EXR.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/options.h"
#include "hfc/methods/cell_tapes.h"
#include "image/image_io.h"
#include "render/lane_op_bound.h"
#include "render/scene_file.h"

namespace frep {

namespace {

double hitShare(const Frame& f) {
  double n = 0;
  for (float h : f.hit) n += h > 0.5f;
  return f.pixels() ? n / f.pixels() : 0;
}

double milliseconds(std::chrono::steady_clock::time_point a,
                    std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

CLI::App* addRenderCommand(CLI::App& app, RenderOptions& o) {
  CLI::App* cmd =
      app.add_subcommand("render", "compile MODEL.hf and render it to a PNG or EXR image");
  addJobOptions(*cmd, o.job);
  cmd->add_option("-o", o.outPath,
                  "output image, .png or .exr (docs/image_format.md); default: MODEL.png in "
                  "the current folder, nothing with --frames")
      ->type_name("out.png|out.exr")
      ->check(CLI::Validator(
          [](std::string& v) {
            return isSupportedOutput(v) ? std::string()
                                        : "the output must end in .png or .exr, got '" + v + "'";
          },
          ""));
  cmd->add_option_function<std::vector<int>>(
         "--crop",
         [&o](const std::vector<int>& v) {
           o.crop = {v[0], v[1], v[2], v[3]};
         },
         "render only the window of W x H pixels at column X, row Y (from the top) of the "
         "image, with the whole image's camera: crops put together equal the whole render; "
         "default: the whole image")
      ->expected(4)
      ->type_name("X Y W H");
  addInteger(*cmd, "--frames", o.frames, 1, 100000,
             "render N frames of the scene and end with one line frames=N median_ms=M fps=F "
             "device=D; default: one frame, no timing line");
  cmd->add_flag(
      "--stats", o.stats,
      "after the render print stats: points=N ops=M ops_per_point=R cells=C tapes=T "
      "for the last frame (points evaluated, tape ops they ran after pruning, sign-grid "
      "cells, distinct pruned tapes; the CPU adds instructions=I gradient_points=G "
      "gradient_instructions=H, the tape instructions the evaluations ran, the points also "
      "evaluated with their gradient and the instructions their gradient tapes ran, and with "
      "--frames a bound: line before the timing line, the median frame against I / (cores x "
      "16 lanes x clock); the GPU gives its full tape length per point, or with its pruned "
      "search the ops per point estimated from the prune masks)");
  addBackendOptions(*cmd, o.backend);
  return cmd;
}

// The --stats line. The CPU counts its points and the ops of the (pruned) tapes they ran; the
// GPU counts no points: it runs the full tape at every point it evaluates, or with the pruned
// search the ops its prune masks leave (an estimate).
static void printStats(const RenderInfo& info, const hfc::Program& program) {
  if (info.points > 0) {
    std::printf(
        "stats: points=%ld ops=%ld ops_per_point=%.1f cells=%ld tapes=%ld instructions=%ld "
        "gradient_points=%ld gradient_instructions=%ld\n",
        info.points, info.ops, static_cast<double>(info.ops) / info.points, info.cells, info.tapes,
        info.instructions, info.gradientPoints, info.gradientInstructions);
  } else if (info.estimatedOpsPerPoint > 0) {
    std::printf(
        "stats: points=n/a ops=n/a ops_per_point=%.1f cells=%ld tapes=%ld (estimated from "
        "the prune masks; full tape %d)\n",
        info.estimatedOpsPerPoint, info.cells, info.tapes, hfc::evaluationOps(program));
  } else {
    std::printf("stats: points=n/a ops=n/a ops_per_point=%d cells=0 tapes=1 (the full tape)\n",
                hfc::evaluationOps(program));
  }
}

int runRender(const RenderOptions& o) {
  BackendChoice choice = resolveBackendChoice(o.backend);
  int frames = o.frames;
  std::string out = o.outPath;
  if (out.empty() && frames == 0)
    out = std::filesystem::path(o.job.modelPath).stem().string() + ".png";

  RenderJob job = prepareJob(o.job);
  if (o.crop != PixelWindow{}) {  // --crop given
    if (!windowFits(o.crop, job.scene.width, job.scene.height))
      throw UsageError("--crop " + std::to_string(o.crop.x) + " " + std::to_string(o.crop.y) + " " +
                       std::to_string(o.crop.width) + " " + std::to_string(o.crop.height) +
                       ": the window must be at least 1x1 and lie inside the " +
                       std::to_string(job.scene.width) + "x" + std::to_string(job.scene.height) +
                       " image");
    job.scene.crop = o.crop;
  }
  std::cout << "scene: " << (job.scenePath.empty() ? "defaults (no scene file)" : job.scenePath)
            << ", " << job.scene.width << "x" << job.scene.height << "\n";

  auto t0 = std::chrono::steady_clock::now();
  ActiveRenderer active = startRenderer(job, choice);
  auto t1 = std::chrono::steady_clock::now();
  std::vector<double> times{active.info.milliseconds > 0 ? active.info.milliseconds
                                                         : milliseconds(t0, t1)};
  Frame frame = std::move(active.first);
  RenderInfo info = active.info;
  for (int i = 1; i < frames; ++i) {
    auto a = std::chrono::steady_clock::now();
    try {
      frame = active.renderer->render(job.scene, info);
    } catch (const std::exception& e) {
      throw AppError(std::string(backendName(active.backend)) + " backend, frame " +
                     std::to_string(i + 1) + ": " + e.what());
    }
    auto b = std::chrono::steady_clock::now();
    times.push_back(info.milliseconds > 0 ? info.milliseconds : milliseconds(a, b));
  }

  std::cout << "backend: " << backendName(active.backend) << " (" << info.device << ")\n";
  std::cout << "method: " << info.methodUsed;
  if (!info.methodReason.empty()) std::cout << " (" << info.methodReason << ")";
  std::cout << "\n";
  if (info.loopCapHits)
    std::cerr << "frep: warning: " << info.loopCapHits << " evaluations stopped at the loop cap\n";
  if (info.stackOverflows)
    std::cerr << "frep: warning: " << info.stackOverflows << " interval stack overflows\n";
  if (info.environmentNonFinite)
    std::cerr << "frep: warning: " << info.environmentNonFinite << " texels of the environment "
              << info.environmentPath << " are NaN or inf; they read as 0\n";
  if (info.nonFiniteSamples)
    std::cerr << "frep: warning: " << info.nonFiniteSamples
              << " pixels had a NaN or inf colour; those channels are 0\n";
  std::printf("hit pixels: %.2f%%\n", 100.0 * hitShare(frame));
  if (o.stats) printStats(info, job.program);

  if (!out.empty()) {
    try {
      writeFrame(frame, out);
    } catch (const ImageError& e) {
      throw AppError(e.what());
    }
    std::cout << "wrote " << out << "\n";
  }
  if (frames > 0) {
    std::vector<double> sorted = times;
    std::sort(sorted.begin(), sorted.end());
    size_t n = sorted.size();
    double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    if (o.stats) {  // before the timing line, which stays the last
      const std::string bound =
          laneOpBoundLine(info.instructions, info.evaluatorThreads, median, cpuinfoMHz());
      if (!bound.empty()) std::printf("%s\n", bound.c_str());
    }
    std::printf("frames=%d median_ms=%.3f fps=%.2f device=%s\n", frames, median,
                median > 0 ? 1000.0 / median : 0.0, info.device.c_str());
  }
  std::cout.flush();
  return 0;
}

}  // namespace frep
