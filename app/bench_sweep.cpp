// The sweep grid of the accuracy benchmark and its Pareto front.
#include "app/bench_sweep.h"

#include <cmath>
#include <cstdio>

namespace frep {

bool sameConfig(const MethodParams& a, const MethodParams& b) {
  if (a.method != b.method) return false;
  switch (a.method) {
    case Method::Approx: return a.step == b.step && a.tolerance == b.tolerance;
    case Method::Interval: return a.intervalStack == b.intervalStack && a.tolerance == b.tolerance;
    case Method::Analytic: return true;
    case Method::Auto:
      return a.step == b.step && a.tolerance == b.tolerance && a.intervalStack == b.intervalStack;
  }
  return false;
}

std::string configLabel(const MethodParams& p) {
  char b[96];
  switch (p.method) {
    case Method::Approx:
      std::snprintf(b, sizeof b, "approx step=%g tol=%g", p.step, p.tolerance);
      return b;
    case Method::Interval:
      std::snprintf(b, sizeof b, "interval stack=%d tol=%g", p.intervalStack, p.tolerance);
      return b;
    case Method::Analytic: return "analytic";
    case Method::Auto: return "auto";
  }
  return "?";
}

std::vector<SweepConfig> sweepConfigs(const MethodParams& defaults, bool analyticApplies,
                                      bool quick) {
  const std::vector<float> steps =
      quick ? std::vector<float>{0.2f, 0.05f} : std::vector<float>{0.4f, 0.2f, 0.1f, 0.05f, 0.025f};
  const std::vector<float> tols =
      quick ? std::vector<float>{1e-3f, 1e-4f} : std::vector<float>{1e-3f, 1e-4f, 1e-5f};
  const std::vector<int> stacks = quick ? std::vector<int>{8, 32} : std::vector<int>{8, 16, 32, 64};
  std::vector<SweepConfig> out;
  auto add = [&](MethodParams p) { out.push_back({p, sameConfig(p, defaults)}); };
  for (float s : steps)
    for (float t : tols) {
      MethodParams p = defaults;
      p.method = Method::Approx, p.step = s, p.tolerance = t;
      add(p);
    }
  for (int k : stacks)
    for (float t : tols) {
      MethodParams p = defaults;
      p.method = Method::Interval, p.intervalStack = k, p.tolerance = t;
      add(p);
    }
  if (analyticApplies) {
    MethodParams p = defaults;
    p.method = Method::Analytic;
    add(p);
  }
  MethodParams a = defaults;
  a.method = Method::Auto;
  add(a);
  bool found = false;
  for (const SweepConfig& c : out) found = found || c.isDefault;
  if (!found && (defaults.method != Method::Analytic || analyticApplies))
    out.push_back({defaults, true});
  return out;
}

std::vector<bool> paretoFront(const std::vector<double>& ms, const std::vector<double>& error) {
  std::vector<bool> on(ms.size(), false);
  for (size_t i = 0; i < ms.size(); ++i) {
    if (std::isnan(ms[i]) || std::isnan(error[i])) continue;
    bool dominated = false;
    for (size_t j = 0; j < ms.size() && !dominated; ++j) {
      if (j == i || std::isnan(ms[j]) || std::isnan(error[j])) continue;
      dominated = ms[j] <= ms[i] && error[j] <= error[i] && (ms[j] < ms[i] || error[j] < error[i]);
    }
    on[i] = !dominated;
  }
  return on;
}

}  // namespace frep
