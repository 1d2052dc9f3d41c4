// bench_analytic: the analytic method's ray routine, scalar (analyticIntersect<float>, one ray
// per call) against the packet routine (hfc::AnalyticPacket, 16 rays per call, every
// instruction-set variant this processor has), as Google Benchmark microbenchmarks on one
// thread: one iteration traces every ray once; counters give ns per ray and rays per
// second, and the last table the packet's speed-up over the scalar routine in the same run
// (medians when --runs > 1). The rays start outside the model's box and aim at random points
// in it (about half hit), entering and, with --exit, leaving. Not a test.
//
//   bench_analytic [--model FILE.hf] [--rays N] [--runs N] [--seconds S] [--box B] [--exit]
//                  [--benchmark_...]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

#include "hfc/compile.h"
#include "hfc/methods/analytic.h"
#include "hfc/methods/analytic_packet.h"

namespace {

struct Rays {
  std::vector<float> ox, oy, oz, dx, dy, dz, t0, t1;
  int size() const { return static_cast<int>(ox.size()); }
};

Rays makeRays(int n, float box) {
  Rays r;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int i = 0; i < n; ++i) {
    float o[3], d[3], len = 0;
    for (int a = 0; a < 3; ++a) o[a] = u(rng) * box * 2.5f;
    for (int a = 0; a < 3; ++a) d[a] = u(rng) * box * 0.5f - o[a], len += d[a] * d[a];
    len = std::sqrt(len);
    r.ox.push_back(o[0]), r.oy.push_back(o[1]), r.oz.push_back(o[2]);
    r.dx.push_back(d[0] / len), r.dy.push_back(d[1] / len), r.dz.push_back(d[2] / len);
    r.t0.push_back(0.0f), r.t1.push_back(len + 2 * box);
  }
  return r;
}

// Every ray through the scalar routine; returns the number of hits.
long traceScalar(const hfc::AnalyticModel& m, const Rays& r, bool seekExit, std::vector<float>& t,
                 std::vector<int>& roots) {
  long hits = 0;
  for (int i = 0; i < r.size(); ++i) {
    const float o[3] = {r.ox[i], r.oy[i], r.oz[i]}, d[3] = {r.dx[i], r.dy[i], r.dz[i]};
    const hfc::AnalyticHit h = hfc::analyticIntersect<float>(m, o, d, r.t0[i], r.t1[i], seekExit);
    hits += h.hit;
    t[i] = static_cast<float>(h.t), roots[i] = h.roots;
  }
  return hits;
}

void tracePackets(const hfc::AnalyticPacket& packet, const Rays& r, bool seekExit,
                  std::vector<float>& t, std::vector<int>& roots) {
  bool hit[hfc::AnalyticPacket::kLanes];
  const int n = r.size();
  for (int b = 0; b < n; b += hfc::AnalyticPacket::kLanes) {
    const hfc::AnalyticPacket::Rays rays{std::min(hfc::AnalyticPacket::kLanes, n - b),
                                         &r.ox[b],
                                         &r.oy[b],
                                         &r.oz[b],
                                         &r.dx[b],
                                         &r.dy[b],
                                         &r.dz[b],
                                         &r.t0[b],
                                         &r.t1[b]};
    packet.intersect(rays, seekExit, hit, &t[b], &roots[b]);
  }
}

void setRayCounters(benchmark::State& state, int rays) {
  using benchmark::Counter;
  const double traced = static_cast<double>(state.iterations()) * rays;
  state.SetItemsProcessed(static_cast<int64_t>(traced));
  state.counters["per_ray"] = Counter(traced, Counter::kIsRate | Counter::kInvert);
}

// The console table, then each routine's speed-up over the scalar one (by per_ray, from the
// median row when there are repetitions).
class SpeedUpReporter : public benchmark::ConsoleReporter {
 public:
  SpeedUpReporter() : ConsoleReporter(isatty(STDOUT_FILENO) ? OO_Color : OO_None) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      const bool use =
          run.run_type == Run::RT_Iteration ? run.repetitions <= 1 : run.aggregate_name == "median";
      auto c = run.counters.find("per_ray");
      if (use && c != run.counters.end())
        perRay_.push_back({run.run_name.function_name, c->second.value});
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    if (perRay_.empty() || perRay_.front().first != "scalar") return;  // filtered out
    const double scalar = perRay_.front().second;
    std::printf("\n| routine | ns per ray | speed-up |\n|---|---|---|\n");
    for (const auto& [name, s] : perRay_)
      std::printf("| %s | %.1f | %.2f |\n", name.c_str(), s * 1e9, scalar / s);
  }

 private:
  std::vector<std::pair<std::string, double>> perRay_;  // in run order: scalar first
};

int usage() {
  std::fprintf(
      stderr,
      "usage: bench_analytic [--model FILE.hf] [--rays N] [--runs N] [--seconds S] [--box B] "
      "[--exit] [--benchmark_...]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);  // takes the --benchmark_... flags
  std::string model = std::string(FREP_BENCH_SOURCE_DIR) + "/assets/models/cup.hf";
  int n = 1 << 16, runs = 9;
  double seconds = 0.1;
  float box = 6.0f;
  bool seekExit = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_analytic: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--model")
      model = next();
    else if (a == "--rays")
      n = std::max(16, std::atoi(next()));
    else if (a == "--runs")
      runs = std::max(1, std::atoi(next()));
    else if (a == "--seconds")
      seconds = std::atof(next());
    else if (a == "--box")
      box = static_cast<float>(std::atof(next()));
    else if (a == "--exit")
      seekExit = true;
    else
      return usage();
  }
  auto compiled = hfc::compileFile(model);
  if (!compiled.ok) {
    std::fprintf(stderr, "bench_analytic: %s does not compile\n", model.c_str());
    return 1;
  }
  auto rec = hfc::recogniseAnalytic(compiled.program, {});
  if (!rec.model) {
    std::fprintf(stderr, "bench_analytic: %s: not analytic: %s\n", model.c_str(),
                 rec.reason.c_str());
    return 1;
  }
  const hfc::AnalyticModel& m = *rec.model;
  const Rays r = makeRays(n, box);
  std::vector<float> t(n);
  std::vector<int> roots(n);
  const long hits = traceScalar(m, r, seekExit, t, roots);
  char buf[300];
  std::snprintf(buf, sizeof buf, "%s: %zu leaves, degree %d, %d rays (%.0f%% %s), one thread",
                model.c_str(), m.leaves.size(), m.maxDegree, n, 100.0 * hits / n,
                seekExit ? "leave" : "hit");
  benchmark::AddCustomContext("model", buf);

  auto configure = [&](benchmark::internal::Benchmark* b) {
    b->Unit(benchmark::kMicrosecond)->MinTime(seconds);
    if (runs > 1) b->Repetitions(runs)->ReportAggregatesOnly(true);
  };
  configure(benchmark::RegisterBenchmark("scalar", [&](benchmark::State& s) {
    for (auto _ : s) benchmark::DoNotOptimize(traceScalar(m, r, seekExit, t, roots));
    setRayCounters(s, n);
  }));
  // One packet routine per variant the processor has (FREP_ANALYTIC_ISA picks it at
  // construction; a variant it lacks falls back to another, which is then skipped).
  std::vector<std::unique_ptr<hfc::AnalyticPacket>> packets;
  for (const char* isa : {"avx512", "avx2", "generic"}) {
    setenv("FREP_ANALYTIC_ISA", isa, 1);
    auto packet = std::make_unique<hfc::AnalyticPacket>(m);
    if (std::strcmp(packet->isa(), isa) != 0) continue;
    const hfc::AnalyticPacket& p = *packet;
    packets.push_back(std::move(packet));
    configure(benchmark::RegisterBenchmark((std::string("packet_") + isa).c_str(),
                                           [&, &p = p](benchmark::State& s) {
                                             for (auto _ : s) {
                                               tracePackets(p, r, seekExit, t, roots);
                                               benchmark::ClobberMemory();
                                             }
                                             setRayCounters(s, n);
                                           }));
  }
  unsetenv("FREP_ANALYTIC_ISA");
  SpeedUpReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
