// `frep bench accuracy`: every model x applicable method x backend with the knobs swept
// (bench_sweep.h); per configuration the median ms per frame and the error against the CPU
// backend's double-precision reference of the same view (bench_errors.h); the Pareto front of
// ms against the error score per model and backend, and whether the scene's default is on it.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/bench_common.h"
#include "app/bench_device.h"
#include "app/bench_errors.h"
#include "app/bench_output.h"
#include "app/bench_stats.h"
#include "app/bench_sweep.h"
#include "hfc/methods/method_choice.h"

namespace frep {

namespace {

bool analyticApplies(const RenderJob& job) {
  std::vector<double> a(job.scene.params.begin(), job.scene.params.end());
  a.resize(std::max<size_t>(a.size(), std::max(job.program.aDim, 1)), 0.0);
  return hfc::chooseMethod(job.program, a, hfc::RayMethod::Analytic).ok;
}

// The one number the chart and the front use: the worse of the interior mask error share and
// the depth relative error p99.
double errorScore(const ErrorStats& e) { return std::max(e.interiorMaskShare(), e.depthRelP99); }

struct Row {
  std::string model, backend;
  SweepConfig config;
  std::string used, status = "ok";
  double ms = NAN, score = NAN;
  ErrorStats err;
  bool front = false;
};

std::vector<Cell> cells(const Row& r) {
  const MethodParams& p = r.config.params;
  bool ok = r.status == "ok";
  auto num = [&](double v) {
    Cell c;
    if (ok) c = v;
    return c;
  };
  auto cnt = [&](long v) {
    Cell c;
    if (ok) c = (long long)v;
    return c;
  };
  Cell step, stack, tol;
  if (p.method == Method::Approx || p.method == Method::Auto) step = double(p.step);
  if (p.method == Method::Interval || p.method == Method::Auto) stack = (long long)p.intervalStack;
  if (p.method != Method::Analytic) tol = double(p.tolerance);
  return {r.model,
          r.backend,
          methodName(p.method),
          configLabel(p),
          step,
          tol,
          stack,
          (long long)r.config.isDefault,
          r.used,
          num(r.ms),
          cnt(r.err.missedInterior),
          cnt(r.err.extraInterior),
          cnt(r.err.maskSilhouette),
          num(r.err.interiorMaskShare()),
          num(r.err.depthRelP99),
          num(r.err.depthRelMax),
          num(r.err.normalDegP99),
          num(r.err.colorP99),
          cnt(r.err.nanPixels + r.err.infPixels),
          num(r.score),
          (long long)r.front,
          r.status};
}

// The verdict for one model and backend: the default on the front, on it within the timing
// noise (nothing at most as wrong is more than `margin` times faster), or what beats it.
std::string verdict(const std::vector<Row>& rows, size_t begin, size_t end, double margin) {
  const Row* def = nullptr;
  for (size_t i = begin; i < end; ++i)
    if (rows[i].config.isDefault) def = &rows[i];
  std::ostringstream o;
  if (!def) return "";
  o << def->model << " " << def->backend << ": default " << configLabel(def->config.params);
  if (def->status != "ok") return o.str() + " failed: " + def->status;
  o << " (" << def->ms << " ms, error " << def->score << ")";
  if (def->front) return o.str() + " is on the Pareto front";
  const Row* best = nullptr;  // the fastest other search at most as wrong
  for (size_t i = begin; i < end; ++i) {
    const Row& r = rows[i];
    if (&r == def || r.status != "ok" || !(r.score <= def->score) || !(r.ms <= def->ms)) continue;
    // auto with the scene's knobs that chose the default's method runs the default's search:
    // the difference between their times is noise.
    if (r.config.params.method == Method::Auto && r.used == def->used) continue;
    if (!best || r.ms < best->ms) best = &r;
  }
  if (!best) return o.str() + " is on the front (only auto, the same search, measured faster)";
  const bool beaten = best->ms * margin < def->ms;
  o << (beaten ? " is NOT on the front" : " is on the front within the timing noise");
  o << ": " << configLabel(best->config.params) << " takes " << best->ms << " ms ("
    << best->ms / def->ms << "x) at error " << best->score;
  return o.str();
}

}  // namespace

int runAccuracy(const AccuracyOptions& o) {
  BenchCommon c = o.common;
  if (!c.size) c.size = std::make_pair(128, 128);
  makeOutDir(c.outDir);
  const std::vector<std::string>& models = o.models.empty() ? table1Models() : o.models;
  std::vector<Row> rows;
  std::vector<std::pair<size_t, size_t>> groups;  // [begin, end) per model and backend
  DeviceLines lines;
  int failures = 0;
  for (const std::string& model : models) {
    RenderJob job = benchJob(c, model);
    BackendChoice refChoice;
    refChoice.backend = Backend::Cpu;
    refChoice.reference = true;
    std::cout << model << ": reference ... " << std::flush;
    ActiveRenderer ref = startRenderer(job, refChoice);
    std::cout << ref.info.milliseconds << " ms\n";
    std::vector<SweepConfig> configs =
        sweepConfigs(job.scene.method, analyticApplies(job), o.quick);
    for (Backend b : c.backends) {
      size_t begin = rows.size();
      BackendChoice choice;
      choice.backend = b;
      choice.context = c.context;
      std::unique_ptr<Renderer> renderer;
      std::string startError;
      try {
        ActiveRenderer a = startRenderer(job, choice);
        renderer = std::move(a.renderer);
        (b == Backend::Gpu ? lines.gpu : lines.cpu) = a.info.device;
      } catch (const std::exception& e) {
        startError = e.what();
      }
      for (const SweepConfig& cfg : configs) {
        Row r;
        r.model = model, r.backend = backendName(b), r.config = cfg;
        if (!renderer) {
          r.status = "error: " + startError;
        } else {
          Scene scene = job.scene;
          scene.method = cfg.params;
          try {
            Timing t = timeFrames(*renderer, scene, 1, o.frames);
            r.ms = spreadOf(t.ms).median;
            r.used = t.info.methodUsed;
            r.err = errorsAgainst(t.last, ref.first);
            r.score = errorScore(r.err);
          } catch (const std::exception& e) {
            r.status = std::string("error: ") + e.what();
          }
        }
        if (r.status != "ok") ++failures;
        std::cout << "  " << r.backend << " " << configLabel(cfg.params) << ": "
                  << (r.status == "ok"
                          ? std::to_string(r.ms) + " ms, error " + std::to_string(r.score)
                          : r.status)
                  << "\n";
        rows.push_back(r);
      }
      std::vector<double> ms, score;
      for (size_t i = begin; i < rows.size(); ++i)
        ms.push_back(rows[i].ms), score.push_back(rows[i].score);
      std::vector<bool> front = paretoFront(ms, score);
      for (size_t i = begin; i < rows.size(); ++i) rows[i].front = front[i - begin];
      groups.emplace_back(begin, rows.size());
    }
  }

  Table t;
  t.columns = {"model",
               "backend",
               "method",
               "config",
               "step",
               "tolerance",
               "stack",
               "is_default",
               "method_used",
               "median_ms",
               "missed_interior",
               "extra_interior",
               "mask_silhouette",
               "interior_mask_share",
               "depth_rel_p99",
               "depth_rel_max",
               "normal_deg_p99",
               "color_p99",
               "nonfinite_pixels",
               "error_score",
               "on_front",
               "status"};
  for (const Row& r : rows) t.add(cells(r));
  std::ostringstream answer;
  answer << "Is the default on the Pareto front (ms against error_score, per model and "
            "backend)?\n\n";
  for (auto [b, e] : groups) {
    std::string v = verdict(rows, b, e, o.margin);
    if (!v.empty()) {
      answer << "- " << v << "\n";
      std::cout << v << "\n";
    }
  }
  DeviceStamp stamp = makeDeviceStamp(lines, c.size->first, c.size->second);
  stamp.set("frames", std::to_string(o.frames) + " timed after 1 warm-up frame per configuration");
  stamp.set("reference", "CPU backend, reference mode (double precision, fine step)");
  TableText text;
  text.title = "Speed against accuracy";
  text.notes = answer.str() +
               "\nerror_score = max(interior_mask_share, depth_rel_p99). Columns: docs/bench.md.";
  writeTableFiles(t, stamp, text, c.outDir, "accuracy");
  drawCharts(c, "accuracy", (std::filesystem::path(c.outDir) / "accuracy.csv").string(), c.outDir);
  std::cout << "wrote " << c.outDir << "/accuracy.{md,csv,json}\n";
  return failures ? 1 : 0;
}

}  // namespace frep
