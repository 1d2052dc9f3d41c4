// The evaluator's lane-op bound of a frame: the time its tape instructions would take at one
// instruction per lane per cycle on every core, with 16 lanes (the bound frep's figures are
// measured against; docs/ray_methods.md, "Tape pruning per cell"), and the frame against it.
#pragma once

#include <string>

namespace frep {

constexpr int kBoundLanes = 16;

// /proc/cpuinfo's first "cpu MHz" (the nominal clock on these VMs); 0 when it says nothing.
double cpuinfoMHz();

// "bound: instructions=I cores=K lanes=16 clock=C MHz: B ms; the median frame (M ms) is X
// times it, L lane-ops per cycle per core"; empty when the clock or the counts are unknown.
std::string laneOpBoundLine(long instructions, int cores, double frameMs, double clockMHz);

}  // namespace frep
