// `frep bench stability`: every case of the suite (NAME.hf + NAME.scene) rendered by the
// reference and by each method on each backend, each render a `frep render` child process
// with a time limit, so that a crash or a hang is a row of the table and not the end of the
// run. Reports the exit, the time, interior mask errors against the reference, NaN and inf
// pixels and the loop-cap count, and a contact sheet per case. Each time is also given as a
// multiple of the plain sphere's under the same method (the cost bound of the suite).
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
#include <regex>

#include "app/bench_child.h"
#include "app/bench_common.h"
#include "app/bench_contact_sheet.h"
#include "app/bench_device.h"
#include "app/bench_errors.h"
#include "app/bench_output.h"
#include "app/options.h"
#include "image/image_io.h"
#include "render/scene_file.h"

namespace frep {

namespace fs = std::filesystem;

namespace {

struct Run {
  std::string backend, method;  // method "reference": the CPU reference mode
  ChildResult child;
  std::string status, used, exrPath;
  double renderMs = NAN;
  long loopCaps = 0, stackOverflows = 0;
  long nonFiniteColour = 0;  // pixels the renderer reported with a NaN or inf colour
  std::optional<Frame> frame;
};

std::string match(const std::string& text, const std::string& pattern) {
  std::smatch m;
  return std::regex_search(text, m, std::regex(pattern)) ? m[1].str() : std::string();
}

Run renderCase(const StabilityOptions& o, const std::string& hf, const std::string& scene,
               const std::string& backend, const std::string& method, const std::string& work,
               const std::string& name) {
  Run r;
  r.backend = backend, r.method = method;
  r.exrPath = (fs::path(work) / (name + "." + backend + "." + method + ".exr")).string();
  fs::remove(r.exrPath);
  std::vector<std::string> argv{o.childExe.empty() ? selfExecutable() : o.childExe,
                                "render",
                                hf,
                                "--scene",
                                scene,
                                "-o",
                                r.exrPath,
                                "--frames",
                                std::to_string(o.frames)};
  if (o.common.size)
    argv.insert(argv.end(), {"--size", std::to_string(o.common.size->first) + "x" +
                                           std::to_string(o.common.size->second)});
  if (method == "reference")
    argv.push_back("--reference");
  else
    argv.insert(argv.end(), {"--backend", backend, "--method", method, "--context",
                             gpu::contextKindName(o.common.context)});
  r.child = runChild(argv, o.timeoutS, r.exrPath + ".log");
  r.status = describeEnd(r.child);
  const std::string& out = r.child.output;
  if (r.child.end == ChildResult::End::Exited && r.child.code != 0 &&
      out.find("--method analytic:") != std::string::npos)
    r.status = "n/a";  // the model does not qualify for the analytic method
  std::string ms = match(out, "median_ms=([0-9.eE+-]+)");
  if (!ms.empty()) r.renderMs = std::stod(ms);
  r.used = match(out, "method: (\\w+)");
  std::string caps = match(out, "([0-9]+) evaluations stopped at the loop cap");
  if (!caps.empty()) r.loopCaps = std::stol(caps);
  std::string over = match(out, "([0-9]+) interval stack overflows");
  if (!over.empty()) r.stackOverflows = std::stol(over);
  std::string bad = match(out, "([0-9]+) pixels had a NaN or inf colour");
  if (!bad.empty()) r.nonFiniteColour = std::stol(bad);
  if (r.child.ok()) {
    try {
      r.frame = readExr(r.exrPath);
      fs::remove(r.exrPath + ".log");
    } catch (const ImageError& e) {
      r.status = std::string("unreadable output: ") + e.what();
    }
  }
  return r;
}

std::vector<std::string> caseNames(const StabilityOptions& o, const std::string& dir) {
  if (!o.cases.empty()) return o.cases;
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".hf") names.push_back(e.path().stem().string());
  if (ec) throw UsageError("cannot read the cases folder '" + dir + "': " + ec.message());
  std::sort(names.begin(), names.end());
  return names;
}

// The cases whose times are the cost baselines: the plain sphere, and the same sphere
// written so that no method recognises it as polynomial (the reference's sign search).
bool isBaselineCase(const std::string& name) { return name == "sphere" || name == "sphere_search"; }

// What a row's time is compared with: the baseline case's row on the same backend whose
// method ran the same way (the method actually used; the reference with the reference).
struct TimedRow {
  std::string name, backend, method, used;
  double renderMs = NAN;
  bool reference() const { return method == "reference"; }
};

double baselineMs(const std::vector<TimedRow>& rows, const TimedRow& r) {
  double best = NAN;
  for (const TimedRow& b : rows) {
    if (!isBaselineCase(b.name) || b.backend != r.backend || b.reference() != r.reference() ||
        b.used != r.used || std::isnan(b.renderMs))
      continue;
    if (b.reference() || b.method == b.used) return b.renderMs;  // the method itself, not auto
    if (std::isnan(best)) best = b.renderMs;
  }
  return best;
}

double hitPct(const Frame& f) {
  double n = 0;
  for (float h : f.hit) n += h > 0.5f;
  return f.pixels() ? 100.0 * n / double(f.pixels()) : 0;
}

}  // namespace

int runStability(const StabilityOptions& opts) {
  StabilityOptions o = opts;
  if (!o.common.size) o.common.size = std::make_pair(128, 128);
  for (const std::string& m : o.methods) parseMethodName(m);  // a bad name is a usage error
  std::string dir = o.casesDir.empty() ? assetsDir(o.common) + "/models/stability" : o.casesDir;
  std::vector<std::string> names = caseNames(o, dir);
  if (names.empty()) throw UsageError("no cases (NAME.hf) in '" + dir + "'");
  makeOutDir(o.common.outDir);
  std::string work = (fs::path(o.common.outDir) / "stability_frames").string();
  makeOutDir(work);

  Table t;
  t.columns = {"case",        "backend",         "method",         "status",          "exit",
               "wall_s",      "render_ms",       "cost_x_sphere",  "method_used",     "hit_pct",
               "ref_hit_pct", "missed_interior", "extra_interior", "mask_silhouette", "nan_pixels",
               "inf_pixels",  "loop_cap_hits",   "stack_overflows"};
  std::vector<TimedRow> timed;  // one per row of t
  DeviceLines lines;
  int w = o.common.size->first, h = o.common.size->second;
  for (const std::string& name : names) {
    std::string hf = (fs::path(dir) / (name + ".hf")).string();
    std::string scene = (fs::path(dir) / (name + ".scene")).string();
    if (!fs::exists(scene)) scene = findSceneFor(hf);
    if (scene.empty()) throw UsageError("case '" + name + "' has no " + name + ".scene");
    std::vector<Run> runs;
    runs.push_back(renderCase(o, hf, scene, "cpu", "reference", work, name));
    for (Backend b : o.common.backends)
      for (const std::string& m : o.methods)
        runs.push_back(renderCase(o, hf, scene, backendName(b), m, work, name));
    const std::optional<Frame>& ref = runs.front().frame;
    std::vector<std::optional<Frame>> tiles;
    for (const Run& r : runs) {
      std::cout << name << " " << r.backend << " " << r.method << ": " << r.status << " ("
                << r.child.wallS << " s)\n";
      Cell missed, extra, sil, nan, inf, hit, refHit;
      if (r.frame) {
        long nn = 0, ni = 0;
        countNonFinite(*r.frame, nn, ni);
        // The renderers write a non-finite colour channel as 0 and report the pixel: those
        // count as NaN pixels here, beside any the written frame still holds.
        nan = (long long)(nn + r.nonFiniteColour), inf = (long long)ni, hit = hitPct(*r.frame);
        std::string dev = match(r.child.output, "device=(.*)");
        if (!dev.empty() && r.method != "reference")
          (r.backend == "gpu" ? lines.gpu : lines.cpu) = dev;
      }
      if (ref) refHit = hitPct(*ref);
      if (r.frame && ref && r.frame->width == ref->width && r.frame->height == ref->height) {
        ErrorStats e = errorsAgainst(*r.frame, *ref);
        missed = (long long)e.missedInterior, extra = (long long)e.extraInterior;
        sil = (long long)e.maskSilhouette;
      }
      Cell exitCode =
          r.child.end == ChildResult::End::Exited ? Cell((long long)r.child.code) : Cell();
      Cell renderMs = std::isnan(r.renderMs) ? Cell() : Cell(r.renderMs);
      t.add({name, r.backend, r.method, r.status, exitCode, r.child.wallS, renderMs, Cell(), r.used,
             hit, refHit, missed, extra, sil, nan, inf, (long long)r.loopCaps,
             (long long)r.stackOverflows});
      timed.push_back({name, r.backend, r.method, r.used, r.renderMs});
      std::optional<Frame> tile = r.frame;
      if (tile && (tile->width != w || tile->height != h)) tile.reset();
      tiles.push_back(std::move(tile));
    }
    try {
      writeContactSheet(tiles, w, h,
                        (fs::path(o.common.outDir) / ("stability_" + name + ".png")).string());
    } catch (const std::exception& e) {
      std::cerr << "frep: warning: contact sheet of " << name << ": " << e.what() << "\n";
    }
  }
  const size_t costColumn = t.column("cost_x_sphere");
  for (size_t i = 0; i < timed.size(); ++i) {
    const double base = baselineMs(timed, timed[i]);
    if (!std::isnan(base) && base > 0 && !std::isnan(timed[i].renderMs))
      t.rows[i][costColumn] = timed[i].renderMs / base;
  }
  DeviceStamp stamp = makeDeviceStamp(lines, w, h);
  stamp.set("frames", std::to_string(o.frames) + " per render, median");
  stamp.set("timeout", std::to_string(o.timeoutS) + " s per render");
  std::string order = "reference";
  for (Backend b : o.common.backends)
    for (const std::string& m : o.methods) order += std::string(", ") + backendName(b) + " " + m;
  stamp.set("contact sheet order", order);
  TableText text;
  text.title = "Stability suite";
  text.notes =
      "Each row is one `frep render` child process; the contact sheets stability_CASE.png show "
      "the tiles in the order above (dark red: no image; magenta: NaN or infinite colour). "
      "Mask errors are interior ones against the reference (silhouettes counted apart). "
      "cost_x_sphere: render_ms over the plain sphere's (sphere, or sphere_search for the "
      "reference's sign search) on the same backend with the same method used. "
      "Columns: docs/bench.md.";
  writeTableFiles(t, stamp, text, o.common.outDir, "stability");
  std::cout << "wrote " << o.common.outDir << "/stability.{md,csv,json}\n";
  return 0;
}

}  // namespace frep
