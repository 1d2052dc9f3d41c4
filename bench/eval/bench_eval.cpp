// bench_eval: batch-evaluator throughput (not a test). For the Virtual Shikki model
// (assets/models/shikki.hf, when the compiler is built) and a generated model of >= 5,000
// operations: evaluations per second and lane-operations per cycle per core, medians of several
// runs, on one thread and on all threads. Lane-ops = tape instructions x evaluations; cycles =
// time x clock, the clock read from /proc/cpuinfo "cpu MHz" (also shown: a clock measured with a
// chain of dependent multiplies, which sees turbo).
//
//   bench_eval [--model FILE.hf]... [--ops N] [--points N] [--runs N] [--seconds S] [--threads N]
//              [--no-grad] [--chunk-sweep]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <ctime>
#include <vector>

#include "bench/eval/random_model.h"
#include "hfc/batch/batch_evaluator.h"
#include "hfc/batch/run_tape.h"
#include "hfc/batch/tape.h"
#ifdef FREP_BENCH_HAVE_COMPILER
#include "hfc/compile.h"
#endif

namespace {

using Clock = std::chrono::steady_clock;

double cpuinfoMHz() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("cpu MHz", 0) == 0) return std::atof(line.substr(line.find(':') + 1).c_str());
  return 0.0;
}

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
};

struct Figures {
  double evalsPerSec = 0;
  double evalsPerSecAll = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Evaluations per second of one thread, median of runs; each run repeats one batch of points
// for about `seconds`.
enum class Kind { Value, Grad };

struct Rate {
  double wall = 0, cpu = 0;  // evaluations per second of wall time / of the thread's CPU time
};

Rate runOne(const hfc::Program& p, Kind kind, const Options& o, int runs, double seconds, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.5f, 1.5f);
  const int n = o.points;
  std::vector<float> xs(n), ys(n), zs(n), out(n), gx(n), gy(n), gz(n);
  for (int i = 0; i < n; ++i) {
    xs[i] = u(rng);
    ys[i] = u(rng);
    zs[i] = u(rng);
  }
  hfc::BatchEvaluator be(p);
  auto once = [&] {
    if (kind == Kind::Value)
      be.eval(xs.data(), ys.data(), zs.data(), out.data(), n);
    else
      be.evalGrad(xs.data(), ys.data(), zs.data(), out.data(), gx.data(), gy.data(), gz.data(), n);
  };
  once();  // compile the tape, warm the caches
  auto t0 = Clock::now();
  long calls = 0;
  while (std::chrono::duration<double>(Clock::now() - t0).count() < seconds / 4) {
    once();
    ++calls;
  }
  long per = std::max<long>(1, calls * 4 / std::max(1, runs) / 2);
  std::vector<double> wall, cpu;
  for (int r = 0; r < runs; ++r) {
    auto a = Clock::now();
    double c = threadSeconds();
    for (long i = 0; i < per; ++i) once();
    double s = std::chrono::duration<double>(Clock::now() - a).count();
    wall.push_back(static_cast<double>(per) * n / s);
    cpu.push_back(static_cast<double>(per) * n / (threadSeconds() - c));
  }
  return {median(wall), median(cpu)};
}

Rate runAll(const hfc::Program& p, Kind kind, const Options& o, int threads) {
  std::vector<Rate> rates(threads);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] { rates[t] = runOne(p, kind, o, o.runs, o.seconds, 100 + t); });
  for (auto& th : pool) th.join();
  Rate sum;
  for (const Rate& r : rates) {
    sum.wall += r.wall;
    sum.cpu += r.cpu;
  }
  return sum;
}

void report(const Workload& w, const Options& o, double clk, int threads) {
  using namespace hfc::batch;
  const Tape vt = buildTape(lowerToLir(w.prog, std::vector<double>(std::max(w.prog.aDim, 0), 0.0), LirMode::Value));
  const Tape gt = buildTape(lowerToLir(w.prog, std::vector<double>(std::max(w.prog.aDim, 0), 0.0), LirMode::Grad));
  std::printf("\n== %s: %d IR ops (%zu instructions), value tape %d ops / %d registers%s, gradient tape %d ops\n",
              w.name.c_str(), frep::bench::countOps(w.prog), w.prog.code.size(), vt.opCount, vt.regCount,
              vt.hasControl ? " (control flow)" : "", gt.opCount);
  std::printf("  lanes per register (chunk): value %d, gradient %d (gradient tape %d registers)\n",
              chooseChunk(o.points, vt), chooseChunk(o.points, gt), gt.regCount);
  if (o.chunkSweep) {  // A/B of chunk sizes in one process, one thread, value tape
    for (int c : kChunkSizes) {
      forceChunk(c);
      Rate r = runOne(w.prog, Kind::Value, o, o.runs, o.seconds, 7);
      std::printf("  chunk %3d: %9.3f M evals/s CPU-time %6.2f lane-ops/cycle/core\n", c, r.cpu / 1e6,
                  vt.opCount * r.cpu / (clk * 1e6));
    }
    forceChunk(0);
  }
  const int nk = o.grad ? 2 : 1;
  for (int k = 0; k < nk; ++k) {
    Kind kind = k == 0 ? Kind::Value : Kind::Grad;
    const int ops = k == 0 ? vt.opCount : gt.opCount;
    Rate one = runOne(w.prog, kind, o, o.runs, o.seconds, 7);
    Rate all = runAll(w.prog, kind, o, threads);
    auto lpc = [&](double evals, int cores) { return ops * evals / (cores * clk * 1e6); };
    const char* what = k == 0 ? "value" : "grad";
    std::printf("  %-5s 1 thread : %9.3f M evals/s wall %6.2f lane-ops/cycle/core | %9.3f M evals/s CPU-time %6.2f lane-ops/cycle/core\n",
                what, one.wall / 1e6, lpc(one.wall, 1), one.cpu / 1e6, lpc(one.cpu, 1));
    std::printf("  %-5s %2d threads: %8.3f M evals/s wall %6.2f lane-ops/cycle/core | %9.3f M evals/s CPU-time %6.2f lane-ops/cycle/core\n",
                what, threads, all.wall / 1e6, lpc(all.wall, threads), all.cpu / 1e6, lpc(all.cpu, threads));
  }
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    auto next = [&] { return i + 1 < argc ? argv[++i] : ""; };
    if (!std::strcmp(argv[i], "--model")) o.models.push_back(next());
    else if (!std::strcmp(argv[i], "--ops")) o.ops = std::atoi(next());
    else if (!std::strcmp(argv[i], "--points")) o.points = std::atoi(next());
    else if (!std::strcmp(argv[i], "--runs")) o.runs = std::max(1, std::atoi(next()));
    else if (!std::strcmp(argv[i], "--seconds")) o.seconds = std::atof(next());
    else if (!std::strcmp(argv[i], "--threads")) o.threads = std::atoi(next());
    else if (!std::strcmp(argv[i], "--no-grad")) o.grad = false;
    else if (!std::strcmp(argv[i], "--chunk-sweep")) o.chunkSweep = true;
    else {
      std::printf("usage: bench_eval [--model FILE.hf]... [--ops N] [--points N] [--runs N] [--seconds S] [--threads N] [--no-grad] [--chunk-sweep]\n");
      return 2;
    }
  }
  const int threads = o.threads > 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency());
  const double mhz = cpuinfoMHz();
  const double measured = measuredMHz();
  std::printf("bench_eval: ISA %s, %d points per call, median of %d runs, %d threads\n",
              hfc::batch::selectedIsaName(), o.points, o.runs, threads);
  std::printf("clock: /proc/cpuinfo %.0f MHz, measured (dependent imul chain) %.0f MHz\n", mhz, measured);
  if (mhz <= 0) {
    std::printf("no 'cpu MHz' in /proc/cpuinfo; using the measured clock\n");
  }
  const double clk = mhz > 0 ? mhz : measured;

  std::vector<Workload> work;
  if (o.models.empty()) o.models.push_back(std::string(FREP_BENCH_SOURCE_DIR) + "/assets/models/shikki.hf");
  for (const std::string& m : o.models) {
#ifdef FREP_BENCH_HAVE_COMPILER
    if (!std::ifstream(m)) {
      std::printf("model %s is missing: skipped\n", m.c_str());
      continue;
    }
    hfc::CompiledModel cm = hfc::compileFile(m);
    if (!cm.ok) {
      std::printf("model %s does not compile: skipped\n", m.c_str());
      for (const auto& d : cm.diagnostics) std::printf("%s", hfc::formatDiagnostic(d).c_str());
      continue;
    }
    work.push_back({m.substr(m.find_last_of('/') + 1), std::move(cm.program)});
#else
    std::printf("model %s: skipped, this build has no HyperFun compiler (hfc::compileFile)\n", m.c_str());
#endif
  }
  frep::bench::RandomModel gen(12345);
  work.push_back({"generated CSG model (seed 12345)", gen.build(o.ops)});
  for (const Workload& w : work) report(w, o, clk, threads);
  return 0;
}
