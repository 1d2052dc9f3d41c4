// bench_eval: batch-evaluator throughput, as Google Benchmark microbenchmarks (not a test).
// For the Virtual Shikki model (assets/models/shikki.hf; skipped when missing) and a
// generated model of >= 5,000 operations: BatchEvaluator::eval and evalGrad over one batch of
// points per iteration, on one thread (CPU time) and on all threads (wall time, one
// evaluator per thread). Counters: evaluations per second, ns per point, and lane-operations
// per cycle per core = tape instructions x evaluations / (seconds x clock); the clock is
// /proc/cpuinfo "cpu MHz" (the measured clock of a chain of dependent multiplies, which sees
// turbo, is in the context lines for rescaling).
//
// A context line gives the machine ceiling (machine_ceiling.h) at the measured clock.
//
//   bench_eval [--model FILE.hf]... [--ops N] [--points N] [--runs N] [--seconds S]
//              [--threads N] [--no-grad] [--chunk-sweep] [--benchmark_...]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "bench/eval/machine_ceiling.h"
#include "bench/eval/random_model.h"
#include "hfc/batch/batch_evaluator.h"
#include "hfc/batch/run_tape.h"
#include "hfc/batch/tape.h"
#include "hfc/compile.h"
#include "render/lane_op_bound.h"

namespace {

// CPU time of the calling thread: unlike wall time, it does not count time the thread spent
// descheduled, so figures stay meaningful on a contended machine.
double threadSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// Core clock from a chain of dependent 64-bit multiplies (3 cycles each on current x86 cores;
// chains of adds are no good: some cores execute add-immediate chains at rename).
double measuredMHz() {
  const long n = 50000000;
  double best = 0;
  for (int rep = 0; rep < 3; ++rep) {
    double t0 = threadSeconds();
    long v = 3;
    for (long i = 0; i < n; ++i)
      asm volatile("imul %0, %0\n\timul %0, %0\n\timul %0, %0\n\timul %0, %0" : "+r"(v));
    best = std::max(best, 3.0 * 4.0 * n / (threadSeconds() - t0) / 1e6);
  }
  return best;
}

struct Options {
  std::vector<std::string> models;
  int ops = 5000, points = 8192, runs = 7, threads = 0;
  double seconds = 0.25;
  bool grad = true;
  bool chunkSweep = false;
};

struct Workload {
  std::string name;
  hfc::Program prog;
  int valueOps = 0, gradOps = 0;  // instructions of the evaluation tapes (lane-op figures)
};

enum class Kind { Value, Grad };

struct Points {
  std::vector<float> x, y, z;
};

Points randomPoints(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.5f, 1.5f);
  Points p{std::vector<float>(n), std::vector<float>(n), std::vector<float>(n)};
  for (int i = 0; i < n; ++i) {
    p.x[i] = u(rng);
    p.y[i] = u(rng);
    p.z[i] = u(rng);
  }
  return p;
}

// One iteration = one call over `points` points. chunk > 0 forces the lanes per register
// (one thread only: the setting is global).
void evalBench(benchmark::State& state, const Workload& w, Kind kind, int points, double clockMHz,
               int chunk) {
  const int n = points;
  const Points pts = randomPoints(n, 7 + static_cast<unsigned>(state.thread_index()));
  std::vector<float> out(n), gx(n), gy(n), gz(n);
  hfc::BatchEvaluator be(w.prog);
  auto once = [&] {
    if (kind == Kind::Value)
      be.eval(pts.x.data(), pts.y.data(), pts.z.data(), out.data(), n);
    else
      be.evalGrad(pts.x.data(), pts.y.data(), pts.z.data(), out.data(), gx.data(), gy.data(),
                  gz.data(), n);
  };
  if (chunk > 0) hfc::batch::forceChunk(chunk);
  once();  // compile the tape, warm the caches
  // The time base of the benchmark's rates: this thread's CPU time on one thread, wall time
  // on several (they run with UseRealTime).
  const bool wall = state.threads() > 1;
  auto seconds = [wall] {
    return wall ? std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
                      .count()
                : threadSeconds();
  };
  const double t0 = seconds();
  for (auto _ : state) {
    once();
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  const double elapsed = seconds() - t0;
  if (chunk > 0) hfc::batch::forceChunk(0);
  // Rates are per thread (Google Benchmark divides by the threads' summed time).
  using benchmark::Counter;
  const double evals = static_cast<double>(state.iterations()) * n;
  const int tapeOps = kind == Kind::Value ? w.valueOps : w.gradOps;
  state.SetItemsProcessed(static_cast<int64_t>(evals));
  state.counters["per_point"] = Counter(evals, Counter::kIsRate | Counter::kInvert);
  // Per core: each thread's own figure, averaged over the threads.
  state.counters["lane_ops_per_cycle"] =
      Counter(tapeOps * evals / (elapsed * clockMHz * 1e6), Counter::kAvgThreads);
  if (state.threads() > 1)
    state.counters["all_threads_evals_per_s"] = Counter(evals * state.threads(), Counter::kIsRate);
}

void registerWorkload(const Workload& w, const Options& o, int threads, double clockMHz) {
  auto reg = [&](const std::string& name, Kind kind, int chunk) {
    auto* b = benchmark::RegisterBenchmark(
        name.c_str(), [&w, kind, chunk, points = o.points, clockMHz](benchmark::State& s) {
          evalBench(s, w, kind, points, clockMHz, chunk);
        });
    b->Unit(benchmark::kMicrosecond)->MinTime(o.seconds);
    if (o.runs > 1) b->Repetitions(o.runs)->ReportAggregatesOnly(true);
    return b;
  };
  for (Kind kind : {Kind::Value, Kind::Grad}) {
    if (kind == Kind::Grad && !o.grad) continue;
    const std::string name = w.name + (kind == Kind::Value ? "/value" : "/grad");
    reg(name, kind, 0);
    if (threads > 1) reg(name, kind, 0)->Threads(threads)->UseRealTime();
  }
  if (o.chunkSweep)  // lanes per register A/B in one process, one thread, value tape
    for (int c : hfc::batch::kChunkSizes)
      reg(w.name + "/value/chunk:" + std::to_string(c), Kind::Value, c);
}

// IR size, tape sizes and the lanes per register picked for this call size.
void describe(Workload& w, const Options& o) {
  using namespace hfc::batch;
  const std::vector<double> params(std::max(w.prog.aDim, 0), 0.0);
  const Tape vt = buildTape(lowerToLir(w.prog, params, LirMode::Value));
  const Tape gt = buildTape(lowerToLir(w.prog, params, LirMode::Grad));
  w.valueOps = vt.opCount;
  w.gradOps = gt.opCount;
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "%d IR ops (%zu instructions), value tape %d ops / %d registers%s, gradient tape "
                "%d ops / %d registers; lanes per register: value %d, gradient %d",
                frep::bench::countOps(w.prog), w.prog.code.size(), vt.opCount, vt.regCount,
                vt.hasControl ? " (control flow)" : "", gt.opCount, gt.regCount,
                chooseChunk(o.points, vt), chooseChunk(o.points, gt));
  benchmark::AddCustomContext(w.name, buf);
}

int usage() {
  std::fprintf(
      stderr,
      "usage: bench_eval [--model FILE.hf]... [--ops N] [--points N] [--runs N] [--seconds S] "
      "[--threads N] [--no-grad] [--chunk-sweep] [--benchmark_...]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);  // takes the --benchmark_... flags
  Options o;
  for (int i = 1; i < argc; ++i) {
    auto next = [&] { return i + 1 < argc ? argv[++i] : ""; };
    if (!std::strcmp(argv[i], "--model"))
      o.models.push_back(next());
    else if (!std::strcmp(argv[i], "--ops"))
      o.ops = std::atoi(next());
    else if (!std::strcmp(argv[i], "--points"))
      o.points = std::max(1, std::atoi(next()));
    else if (!std::strcmp(argv[i], "--runs"))
      o.runs = std::max(1, std::atoi(next()));
    else if (!std::strcmp(argv[i], "--seconds"))
      o.seconds = std::atof(next());
    else if (!std::strcmp(argv[i], "--threads"))
      o.threads = std::atoi(next());
    else if (!std::strcmp(argv[i], "--no-grad"))
      o.grad = false;
    else if (!std::strcmp(argv[i], "--chunk-sweep"))
      o.chunkSweep = true;
    else
      return usage();
  }
  const int threads = o.threads > 0
                          ? o.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const double mhz = frep::cpuinfoMHz();
  const double measured = measuredMHz();
  const double clk = mhz > 0 ? mhz : measured;
  char buf[200];
  benchmark::AddCustomContext("isa", hfc::batch::selectedIsaName());
  benchmark::AddCustomContext("points_per_call", std::to_string(o.points));
  std::snprintf(buf, sizeof buf,
                "%.0f MHz from %s (measured with a dependent imul chain: %.0f MHz)", clk,
                mhz > 0 ? "/proc/cpuinfo" : "the measurement", measured);
  benchmark::AddCustomContext("clock", buf);
  // The ceiling at the measured clock: what straight-line code and one memory-to-memory
  // instruction reach here, beside which the evaluator's lane-op figures are read.
  const frep::bench::MachineCeiling c = frep::bench::measureMachineCeiling(measured);
  if (c.lanes > 0) {
    char cb[480];
    std::snprintf(cb, sizeof cb,
                  "%d lanes; in registers: adds %.2f lane-ops/cycle, divide %.2f and square root "
                  "%.2f cycles per vector; memory to memory (256 lanes): add %.2f cycles per "
                  "vector (%.2f lane-ops/cycle), divide %.2f, square root %.2f",
                  c.lanes, c.registerAddLaneOps, c.registerDivCycles, c.registerSqrtCycles,
                  c.memoryAddCycles, c.memoryAddLaneOps(), c.memoryDivCycles, c.memorySqrtCycles);
    benchmark::AddCustomContext("ceiling", cb);
  }

  std::vector<Workload> work;
  if (o.models.empty())
    o.models.push_back(std::string(FREP_BENCH_SOURCE_DIR) + "/assets/models/shikki.hf");
  for (const std::string& m : o.models) {
    if (!std::ifstream(m)) {
      std::fprintf(stderr, "model %s is missing: skipped\n", m.c_str());
      continue;
    }
    hfc::CompiledModel cm = hfc::compileFile(m);
    if (!cm.ok) {
      std::fprintf(stderr, "model %s does not compile: skipped\n", m.c_str());
      for (const auto& d : cm.diagnostics)
        std::fprintf(stderr, "%s", hfc::formatDiagnostic(d).c_str());
      continue;
    }
    work.push_back({m.substr(m.find_last_of('/') + 1), std::move(cm.program)});
  }
  frep::bench::RandomModel gen(12345);
  work.push_back({"generated_csg_seed12345", gen.build(o.ops)});
  for (Workload& w : work) describe(w, o);
  for (const Workload& w : work) registerWorkload(w, o, threads, clk);  // work no longer grows
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
