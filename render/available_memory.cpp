// availableMemory and formatBytes (Linux: /proc/meminfo, getrlimit, cgroup v2).
#include "render/available_memory.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

namespace frep {

namespace {

// What the source says, or SIZE_MAX.
size_t memAvailable() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  size_t kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024;
  return SIZE_MAX;
}

size_t rlimitLeft(int resource, size_t used) {
  struct rlimit rl {};
  if (getrlimit(resource, &rl) != 0 || rl.rlim_cur == RLIM_INFINITY) return SIZE_MAX;
  return rl.rlim_cur > used ? static_cast<size_t>(rl.rlim_cur) - used : 0;
}

size_t processVirtualBytes() {
  std::ifstream in("/proc/self/statm");
  size_t pages = 0;
  in >> pages;
  return pages * 4096;
}

size_t cgroupLeft() {
  std::ifstream maxFile("/sys/fs/cgroup/memory.max"), curFile("/sys/fs/cgroup/memory.current");
  std::string max;
  size_t cur = 0;
  if (!(maxFile >> max) || max == "max" || !(curFile >> cur)) return SIZE_MAX;
  size_t m = std::stoull(max);
  return m > cur ? m - cur : 0;
}

}  // namespace

size_t availableMemory() {
  size_t vm = processVirtualBytes();
  return std::min({memAvailable(), rlimitLeft(RLIMIT_AS, vm), cgroupLeft()});
}

std::string formatBytes(double bytes) {
  char b[32];
  if (bytes >= 1024.0 * 1024 * 1024)
    std::snprintf(b, sizeof b, "%.1f GiB", bytes / (1024.0 * 1024 * 1024));
  else
    std::snprintf(b, sizeof b, "%.0f MiB", bytes / (1024.0 * 1024));
  return b;
}

}  // namespace frep
