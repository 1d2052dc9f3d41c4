// renderMemoryEstimate and availableMemory (Linux: /proc/meminfo, getrlimit, cgroup v2).
#include "app/memory_budget.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "app/app_error.h"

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

std::string formatBytes(double bytes) {
  char b[32];
  if (bytes >= 1024.0 * 1024 * 1024)
    std::snprintf(b, sizeof b, "%.1f GiB", bytes / (1024.0 * 1024 * 1024));
  else
    std::snprintf(b, sizeof b, "%.0f MiB", bytes / (1024.0 * 1024));
  return b;
}

size_t renderMemoryEstimate(const Scene& scene) {
  return static_cast<size_t>(scene.width) * static_cast<size_t>(scene.height) * kHostBytesPerPixel;
}

size_t availableMemory() {
  size_t vm = processVirtualBytes();
  return std::min({memAvailable(), rlimitLeft(RLIMIT_AS, vm), cgroupLeft()});
}

void checkRenderMemory(const Scene& scene) {
  const size_t need = renderMemoryEstimate(scene), have = availableMemory();
  if (need <= have) return;
  std::ostringstream m;
  m << "a " << scene.width << "x" << scene.height << " render needs about " << formatBytes(need)
    << " of memory (" << kHostBytesPerPixel << " bytes per pixel); only " << formatBytes(have)
    << " are available (free memory, ulimit -v and the cgroup limit): use a smaller --size";
  throw AppError(m.str());
}

}  // namespace frep
