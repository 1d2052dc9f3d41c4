// errorsAgainst: the silhouette classification is frep compare's (its diff image marks each
// mask disagreement as on or off a silhouette); the percentiles are taken here.
#include "app/bench_errors.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "app/bench_stats.h"
#include "app/compare.h"

namespace frep {

namespace {

double angleDeg(const float* p, const float* q) {
  double d = 0, np = 0, nq = 0;
  for (int k = 0; k < 3; ++k)
    d += double(p[k]) * q[k], np += double(p[k]) * p[k], nq += double(q[k]) * q[k];
  if (np == 0 && nq == 0) return 0;
  if (np == 0 || nq == 0) return 180;
  double c = std::clamp(d / std::sqrt(np * nq), -1.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}

}  // namespace

void countNonFinite(const Frame& f, long& nanPixels, long& infPixels) {
  nanPixels = infPixels = 0;
  for (size_t i = 0; i < f.pixels(); ++i) {
    bool nan = false, inf = false;
    auto look = [&](float v) { nan = nan || std::isnan(v), inf = inf || std::isinf(v); };
    for (int k = 0; k < 4; ++k) look(f.color[4 * i + k]);
    look(f.hit[i]);
    if (f.hit[i] > 0.5f) {
      look(f.depth[i]);
      for (int k = 0; k < 3; ++k) look(f.normal[3 * i + k]);
    }
    nanPixels += nan;
    infPixels += inf && !nan;
  }
}

ErrorStats errorsAgainst(const Frame& f, const Frame& ref) {
  Frame diff = diffImage(f, ref);  // throws on a size mismatch
  ErrorStats s;
  s.pixels = static_cast<long>(f.pixels());
  std::vector<double> depth, normal, color;
  color.reserve(f.pixels());
  for (size_t i = 0; i < f.pixels(); ++i) {
    bool h = f.hit[i] > 0.5f, hr = ref.hit[i] > 0.5f;
    s.hits += h;
    s.refHits += hr;
    double c = 0;
    for (int k = 0; k < 3; ++k) {
      double d = std::fabs(double(f.color[4 * i + k]) - ref.color[4 * i + k]);
      c = std::max(c, std::isnan(d) ? INFINITY : d);
    }
    color.push_back(c);
    if (h != hr) {
      bool silhouette = diff.color[4 * i + 1] > 0.5f;  // yellow, not red
      if (silhouette)
        ++s.maskSilhouette;
      else
        ++(h ? s.extraInterior : s.missedInterior);
      continue;
    }
    if (!h) continue;
    double a = f.depth[i], b = ref.depth[i];
    double rel = std::isfinite(a) && std::isfinite(b)
                     ? std::fabs(a - b) / std::max({std::fabs(a), std::fabs(b), 1e-30})
                     : INFINITY;
    depth.push_back(rel);
    double ang = angleDeg(&f.normal[3 * i], &ref.normal[3 * i]);
    normal.push_back(std::isnan(ang) ? INFINITY : ang);
  }
  s.depthRelP99 = depth.empty() ? 0 : quantile(depth, 0.99);
  s.depthRelMax = depth.empty() ? 0 : *std::max_element(depth.begin(), depth.end());
  s.normalDegP99 = normal.empty() ? 0 : quantile(normal, 0.99);
  s.colorP99 = color.empty() ? 0 : quantile(color, 0.99);
  countNonFinite(f, s.nanPixels, s.infPixels);
  return s;
}

}  // namespace frep
