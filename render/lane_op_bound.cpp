// The lane-op bound line of lane_op_bound.h, and the clock it is taken at.
#include "render/lane_op_bound.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace frep {

double cpuinfoMHz() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("cpu MHz", 0) == 0) return std::atof(line.substr(line.find(':') + 1).c_str());
  return 0.0;
}

std::string laneOpBoundLine(long instructions, int cores, double frameMs, double clockMHz) {
  if (instructions <= 0 || cores <= 0 || frameMs <= 0 || clockMHz <= 0) return "";
  const double cyclesPerMs = clockMHz * 1e3;
  const double boundMs = instructions / (static_cast<double>(cores) * kBoundLanes * cyclesPerMs);
  const double laneOpsPerCycle = instructions / (frameMs * cyclesPerMs * cores);
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "bound: instructions=%ld cores=%d lanes=%d clock=%.0f MHz: %.3g ms; the median "
                "frame (%.4g ms) is %.3g times it, %.2f lane-ops per cycle per core",
                instructions, cores, kBoundLanes, clockMHz, boundMs, frameMs, frameMs / boundMs,
                laneOpsPerCycle);
  return buf;
}

}  // namespace frep
