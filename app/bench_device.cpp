// The device stamp: the backends' device lines taken apart, plus /proc/cpuinfo, the commit
// the binary was built from (FREP_GIT_COMMIT, "-dirty" for a changed tree) and the UTC date.
#include "app/bench_device.h"

#include <ctime>
#include <fstream>
#include <thread>

#include "git_commit.h"

namespace frep {

GlStrings parseGpuDeviceLine(const std::string& line) {
  GlStrings g;
  for (const char* kind : {"egl-device", "egl", "osmesa", "glfw"}) {
    std::string key = std::string(" (") + kind + ", ";
    size_t at = line.rfind(key);
    if (at == std::string::npos || line.empty() || line.back() != ')') continue;
    g.renderer = line.substr(0, at);
    g.context = kind;
    size_t v = at + key.size();
    g.version = line.substr(v, line.size() - 1 - v);
    return g;
  }
  g.renderer = line;
  return g;
}

std::string cpuModel() {
  std::ifstream f("/proc/cpuinfo");
  std::string l;
  while (std::getline(f, l))
    if (l.rfind("model name", 0) == 0) {
      size_t c = l.find(':');
      if (c != std::string::npos) return l.substr(l.find_first_not_of(' ', c + 1));
    }
  return "unknown";
}

namespace {

// "CPU Embree 3.13.5, 2 threads, AMD EPYC": the version and the thread count.
void parseCpuDeviceLine(const std::string& line, std::string& embree, std::string& threads) {
  const std::string key = "Embree ";
  size_t e = line.find(key);
  if (e == std::string::npos) return;
  size_t comma = line.find(',', e);
  embree = line.substr(e + key.size(),
                       comma == std::string::npos ? std::string::npos : comma - e - key.size());
  if (comma == std::string::npos) return;
  size_t t = line.find(" thread", comma);
  if (t != std::string::npos) threads = line.substr(comma + 2, t - comma - 2);
}

std::string utcNow() {
  std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return b;
}

}  // namespace

DeviceStamp makeDeviceStamp(const DeviceLines& lines, int width, int height) {
  DeviceStamp s;
  GlStrings gl = parseGpuDeviceLine(lines.gpu);
  s.set("GL_RENDERER", lines.gpu.empty() ? "(no GPU run)" : gl.renderer);
  s.set("GL_VERSION", gl.version);
  s.set("GL context", gl.context);
  s.set("CPU model", cpuModel());
  s.set("CPU hardware threads", std::to_string(std::thread::hardware_concurrency()));
  std::string embree, threads;
  parseCpuDeviceLine(lines.cpu, embree, threads);
  s.set("CPU backend threads", threads);
  s.set("Embree", embree);
  s.set("commit", FREP_GIT_COMMIT);
  s.set("date", utcNow());
  s.set("resolution", std::to_string(width) + "x" + std::to_string(height));
  return s;
}

}  // namespace frep
