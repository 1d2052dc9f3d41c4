// The accuracy benchmark's configurations (each method with its knobs swept: approx step x
// tolerance, interval stack depth x tolerance, analytic, auto; the scene's own configuration
// marked) and the Pareto front of ms against error.
#pragma once

#include <string>
#include <vector>

#include "render/scene.h"

namespace frep {

struct SweepConfig {
  MethodParams params;
  bool isDefault = false;  // the scene file's own configuration
};

// analyticApplies: whether the model qualifies for the analytic method. quick: two values
// per knob. The default configuration is one of the list (added when the grid lacks it).
std::vector<SweepConfig> sweepConfigs(const MethodParams& defaults, bool analyticApplies,
                                      bool quick);

// Whether two configurations run the same search (only the knobs their method reads).
bool sameConfig(const MethodParams& a, const MethodParams& b);

// "approx step=0.05 tol=1e-4", "interval stack=32 tol=1e-4", "analytic", "auto".
std::string configLabel(const MethodParams& p);

// For points (ms, error), lower is better in both: whether each is on the Pareto front (no
// other point is at least as good in both and better in one). NaN points are never on it.
std::vector<bool> paretoFront(const std::vector<double>& ms, const std::vector<double>& error);

}  // namespace frep
