// bench_analytic: the analytic method's ray routine, scalar (analyticIntersect<float>, one ray
// per call) against the packet routine (hfc::AnalyticPacket, 16 rays per call, every
// instruction-set variant this processor has), on one thread: nanoseconds per ray, the median
// of several runs over the same rays, and the packet's speed-up in the same run. The rays
// start outside the model's box and aim at random points in it (about half hit), entering
// and, with --exit, leaving. Not a test.
//
//   bench_analytic [--model FILE.hf] [--rays N] [--runs N] [--box B] [--exit] [--isa NAME]
//
// --isa avx512|avx2|generic: that packet variant only, and no scalar run (for a profiler).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "hfc/compile.h"
#include "hfc/methods/analytic.h"
#include "hfc/methods/analytic_packet.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Rays {
  std::vector<float> ox, oy, oz, dx, dy, dz, t0, t1;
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

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

template <class F>
double nsPerRay(int runs, int n, F f) {
  std::vector<double> t;
  for (int r = 0; r < runs; ++r) {
    const auto a = Clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::nano>(Clock::now() - a).count() / n);
  }
  return median(t);
}

}  // namespace

int main(int argc, char** argv) {
  std::string model = std::string(FREP_BENCH_SOURCE_DIR) + "/assets/models/cup.hf";
  int n = 1 << 16, runs = 9;
  float box = 6.0f;
  bool seekExit = false;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_analytic: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--model") model = next();
    else if (a == "--rays") n = std::max(16, std::atoi(next()));
    else if (a == "--runs") runs = std::max(1, std::atoi(next()));
    else if (a == "--box") box = static_cast<float>(std::atof(next()));
    else if (a == "--exit") seekExit = true;
    else if (a == "--isa") only = next();
    else {
      std::fprintf(stderr, "usage: bench_analytic [--model FILE.hf] [--rays N] [--runs N] [--box B] [--exit] [--isa NAME]\n");
      return 2;
    }
  }
  auto compiled = hfc::compileFile(model);
  if (!compiled.ok) {
    std::fprintf(stderr, "bench_analytic: %s does not compile\n", model.c_str());
    return 1;
  }
  auto rec = hfc::recogniseAnalytic(compiled.program, {});
  if (!rec.model) {
    std::fprintf(stderr, "bench_analytic: %s: not analytic: %s\n", model.c_str(), rec.reason.c_str());
    return 1;
  }
  const Rays r = makeRays(n, box);
  const size_t rays = static_cast<size_t>(n);
  std::vector<char> hit(rays);
  std::vector<float> t(rays);
  std::vector<int> roots(rays);
  long hits = 0;
  const double scalar = !only.empty() ? NAN : nsPerRay(runs, n, [&] {
    for (int i = 0; i < n; ++i) {
      const float o[3] = {r.ox[i], r.oy[i], r.oz[i]}, d[3] = {r.dx[i], r.dy[i], r.dz[i]};
      const hfc::AnalyticHit h = hfc::analyticIntersect<float>(*rec.model, o, d, r.t0[i], r.t1[i], seekExit);
      hit[i] = h.hit, t[i] = static_cast<float>(h.t), roots[i] = h.roots;
    }
  });
  for (char h : hit) hits += h;
  std::printf("model %s: %zu leaves, degree %d, %d rays (%.0f%% %s), %d runs, one thread\n",
              model.c_str(), rec.model->leaves.size(), rec.model->maxDegree, n,
              100.0 * hits / n, seekExit ? "leave" : "hit", runs);
  std::printf("| routine | ns per ray (median) | speed-up |\n|---|---|---|\n");
  std::printf("| scalar | %.1f | 1.00 |\n", scalar);
  for (const char* isa : {"avx512", "avx2", "generic"}) {
    if (!only.empty() && only != isa) continue;
    setenv("FREP_ANALYTIC_ISA", isa, 1);
    hfc::AnalyticPacket packet(*rec.model);
    if (std::strcmp(packet.isa(), isa) != 0) continue;
    bool ph[16];
    const double ns = nsPerRay(runs, n, [&] {
      for (int b = 0; b < n; b += 16) {
        const hfc::AnalyticPacket::Rays rays{std::min(16, n - b), &r.ox[b], &r.oy[b], &r.oz[b],
                                             &r.dx[b], &r.dy[b], &r.dz[b], &r.t0[b], &r.t1[b]};
        packet.intersect(rays, seekExit, ph, &t[b], &roots[b]);
      }
    });
    std::printf("| packet %s | %.1f | %.2f |\n", isa, ns, scalar / ns);
  }
  unsetenv("FREP_ANALYTIC_ISA");
  return 0;
}
