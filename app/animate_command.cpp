// `frep animate`: the command line, then compile once, start one renderer and render the
// slice's frames that are not already on disk, each written atomically (image/ writers).
#include "app/animate_command.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <tuple>
#include <vector>

#include "app/animate_frames.h"
#include "app/animate_progress.h"
#include "app/animate_video.h"
#include "app/app_error.h"
#include "app/options.h"
#include "image/image_io.h"

namespace frep {

namespace {

// A whole-string number; throws std::invalid_argument naming `what`.
template <class T>
T parseWhole(const std::string& v, const std::string& what) {
  T x{};
  auto r = std::from_chars(v.data(), v.data() + v.size(), x);
  if (v.empty() || r.ec != std::errc() || r.ptr != v.data() + v.size())
    throw std::invalid_argument("'" + v + "' is not " + what);
  return x;
}

struct Vary {
  int k;
  double lo, hi;
};

Vary parseVary(const std::string& v) {
  const size_t eq = v.find('='), colon = v.find(':', eq == std::string::npos ? 0 : eq);
  if (eq == std::string::npos || colon == std::string::npos)
    throw std::invalid_argument("expected k=LO:HI (e.g. 1=0:1), got '" + v + "'");
  Vary r{parseWhole<int>(v.substr(0, eq), "a parameter index"),
         parseWhole<double>(v.substr(eq + 1, colon - eq - 1), "a number"),
         parseWhole<double>(v.substr(colon + 1), "a number")};
  if (r.k < 1) throw std::invalid_argument("the parameter index k of a[k] starts at 1");
  return r;
}

std::pair<int, int> parseSlice(const std::string& v) {
  const size_t colon = v.find(':');
  if (colon == std::string::npos)
    throw std::invalid_argument("expected I:J (frames I to J-1), got '" + v + "'");
  std::pair<int, int> r{parseWhole<int>(v.substr(0, colon), "a frame number"),
                        parseWhole<int>(v.substr(colon + 1), "a frame number")};
  if (r.first < 0 || r.second <= r.first)
    throw std::invalid_argument("expected 0 <= I < J, got '" + v + "'");
  return r;
}

// Whether the compiled model reads a[k] (an Op::Param of index k - 1).
bool readsParam(const hfc::Program& p, int k) {
  for (const hfc::Instr& in : p.code)
    if (in.op == hfc::Op::Param && in.ia == k - 1) return true;
  return false;
}

// Makes DIR (and its parents) and checks a file can be made in it. Throws AppError.
void prepareOutputDir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw AppError("output folder '" + dir + "': cannot create it: " + ec.message());
  if (!std::filesystem::is_directory(dir, ec))
    throw AppError("output folder '" + dir + "' is not a folder");
  if (access(dir.c_str(), W_OK | X_OK) != 0)
    throw AppError("output folder '" + dir + "': cannot write to it: " + std::strerror(errno));
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void writeOrThrow(const Frame& f, const std::string& path) {
  try {
    writeFrame(f, path);
  } catch (const ImageError& e) {
    throw AppError(e.what());
  }
}

// An option read by `set` (which throws std::invalid_argument); errors read "NAME: message".
template <class Set>
CLI::Option* addStringOption(CLI::App& cmd, const std::string& name, Set set,
                             const std::string& description) {
  return cmd.add_option_function<std::string>(
      name,
      [set, name](const std::string& v) {
        try {
          set(v);
        } catch (const std::invalid_argument& e) {
          throw CLI::ValidationError(name, e.what());
        }
      },
      description);
}

}  // namespace

CLI::App* addAnimateCommand(CLI::App& app, AnimateOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "animate", "render the frames of MODEL.hf with a parameter a[k] varied, one file a frame");
  addJobOptions(*cmd, o.job);
  addStringOption(
      *cmd, "--vary",
      [&o](const std::string& v) {
        Vary vary = parseVary(v);
        o.varyIndex = vary.k, o.varyLo = vary.lo, o.varyHi = vary.hi;
      },
      "the parameter a[k] that changes: frame i of N sets it to LO + (HI - LO) * i "
      "/ (N - 1)")
      ->type_name("k=LO:HI")
      ->required();
  addInteger(*cmd, "--count", o.count, 1, 10000000, "frames in the whole animation (N)")
      ->required();
  cmd->add_option("-o", o.outDir, "output folder: DIR/frame_0000.exr ... (made when missing)")
      ->type_name("DIR")
      ->required();
  addNumber(*cmd, "--orbit", o.orbitDeg, -1e6, 1e6,
            "turn the camera by DEGREES * i / N about the target (axis: the camera's up) at "
            "frame i; default: 0, a fixed camera")
      ->type_name("DEGREES");
  addStringOption(
      *cmd, "--frames", [&o](const std::string& v) { std::tie(o.first, o.end) = parseSlice(v); },
      "render only frames I to J-1 of the N (what one farm task runs); default: all")
      ->type_name("I:J");
  cmd->add_option("--format", o.format, "frame files: exr (every layer) or png; default: exr")
      ->type_name("exr|png")
      ->check(CLI::IsMember({"exr", "png"}));
  cmd->add_option("--video", o.video,
                  "afterwards assemble all N frames into this video with ffmpeg (when "
                  "installed); default: none")
      ->type_name("out.mp4");
  addNumber(*cmd, "--fps", o.fps, 0.01, 1000, "frames per second of --video; default: 24");
  addBackendOptions(*cmd, o.backend);
  return cmd;
}

int runAnimate(const AnimateOptions& o) {
  BackendChoice choice = resolveBackendChoice(o.backend);
  const int end = o.end < 0 ? o.count : o.end;
  if (end > o.count)
    throw UsageError("--frames " + std::to_string(o.first) + ":" + std::to_string(end) +
                     ": the animation has " + std::to_string(o.count) + " frames (0 to " +
                     std::to_string(o.count - 1) + ")");
  if (!o.video.empty() && !ffmpegAvailable()) throw AppError(ffmpegMissingMessage());

  RenderJob job = prepareJob(o.job);
  if (!readsParam(job.program, o.varyIndex))
    std::cerr << "frep: warning: the model does not read a[" << o.varyIndex
              << "]; --vary changes nothing in its shape\n";
  prepareOutputDir(o.outDir);

  AnimationPlan plan;
  plan.base = job.scene;
  plan.varyIndex = o.varyIndex;
  plan.lo = o.varyLo, plan.hi = o.varyHi;
  plan.orbitDeg = o.orbitDeg;
  plan.count = o.count;
  plan.dir = o.outDir;
  plan.extension = "." + o.format;

  std::vector<int> todo;
  for (int i = o.first; i < end; ++i)
    if (!frameComplete(framePath(plan, i), job.scene.width, job.scene.height)) todo.push_back(i);
  const int skipped = end - o.first - static_cast<int>(todo.size());
  if (skipped > 0)
    std::cerr << "frep animate: " << skipped << " of " << end - o.first
              << " frames already on disk, skipped\n";

  AnimateProgress progress(static_cast<int>(todo.size()), stderrIsTerminal());
  std::vector<double> times;
  std::string device;
  if (!todo.empty()) {
    job.scene = frameScene(plan, todo.front());
    ActiveRenderer active = startRenderer(job, choice);
    device = std::string(backendName(active.backend)) + " (" + active.info.device + ")";
    times.push_back(active.info.milliseconds);
    writeOrThrow(active.first, framePath(plan, todo.front()));
    progress.frameDone(todo.front(), framePath(plan, todo.front()));
    active.first = Frame{};
    RenderInfo info = active.info;
    for (size_t n = 1; n < todo.size(); ++n) {
      const int i = todo[n];
      Frame f;
      try {
        f = active.renderer->render(frameScene(plan, i), info);
      } catch (const std::exception& e) {
        throw AppError(std::string(backendName(active.backend)) + " backend, frame " +
                       std::to_string(i) + ": " + e.what());
      }
      times.push_back(info.milliseconds);
      writeOrThrow(f, framePath(plan, i));
      progress.frameDone(i, framePath(plan, i));
    }
    progress.finish();
  }
  std::printf("frames=%d rendered=%d skipped=%d seconds=%.3f median_ms=%.3f device=%s\n",
              end - o.first, static_cast<int>(todo.size()), skipped, progress.seconds(),
              median(times), device.empty() ? "none" : device.c_str());
  std::fflush(stdout);

  if (!o.video.empty()) {
    for (int i = 0; i < o.count; ++i)
      if (!frameComplete(framePath(plan, i), job.scene.width, job.scene.height))
        throw AppError("--video: frame " + std::to_string(i) + " of " + std::to_string(o.count) +
                       " is not on disk (render every frame first)");
    assembleVideo(plan.dir, framePattern(plan), o.fps, o.video);
    std::cout << "wrote " << o.video << "\n";
  }
  return 0;
}

}  // namespace frep
