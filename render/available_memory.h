// What memory this process may still allocate, from every source that limits it:
// MemAvailable, the address-space limit (ulimit -v) and the cgroup's memory.max. Renders and
// image reads check their estimate against it before allocating.
#pragma once

#include <cstddef>
#include <string>

namespace frep {

// The bytes this process may still allocate; SIZE_MAX when nothing says.
size_t availableMemory();

// "1.5 GiB", "320 MiB": for messages.
std::string formatBytes(double bytes);

}  // namespace frep
