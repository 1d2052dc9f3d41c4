// quantile, spreadOf and the timing loop of the benchmarks.
#include "app/bench_stats.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace frep {

double quantile(std::vector<double> s, double q) {
  if (s.empty()) return NAN;
  std::sort(s.begin(), s.end());
  double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(s.size() - 1);
  size_t lo = static_cast<size_t>(std::floor(pos));
  size_t hi = std::min(lo + 1, s.size() - 1);
  double f = pos - static_cast<double>(lo);
  if (f == 0 || s[hi] == s[lo]) return s[lo];  // also keeps inf - inf out
  return s[lo] + f * (s[hi] - s[lo]);
}

Spread spreadOf(const std::vector<double>& s) {
  return {quantile(s, 0.5), quantile(s, 0.1), quantile(s, 0.9)};
}

Timing timeFrames(Renderer& r, const Scene& scene, int warmups, int frames) {
  Timing t;
  for (int i = 0; i < warmups; ++i) t.last = r.render(scene, t.info);
  for (int i = 0; i < frames; ++i) {
    auto a = std::chrono::steady_clock::now();
    t.last = r.render(scene, t.info);
    auto b = std::chrono::steady_clock::now();
    double wall = std::chrono::duration<double, std::milli>(b - a).count();
    t.ms.push_back(t.info.milliseconds > 0 ? t.info.milliseconds : wall);
  }
  return t;
}

}  // namespace frep
