// The device stamp of a benchmark: which GPU (GL_RENDERER, GL_VERSION and the context path,
// read from the GPU backend's device line), which CPU (model, hardware threads, the CPU
// backend's threads), the Embree version, the commit frep was built at, the date and the size.
#pragma once

#include <string>

#include "app/bench_table.h"

namespace frep {

struct DeviceLines {
  std::string gpu;  // RenderInfo::device of a GPU render, "" when none ran
  std::string cpu;  // RenderInfo::device of a CPU render, "" when none ran
};

// GL_RENDERER, GL context and GL_VERSION out of a GPU device line
// "RENDERER (KIND, VERSION)"; the whole line as the renderer when it has another shape.
struct GlStrings {
  std::string renderer, context, version;
};
GlStrings parseGpuDeviceLine(const std::string& line);

// The stamp for a run at width x height: the fields docs/bench.md lists.
DeviceStamp makeDeviceStamp(const DeviceLines& lines, int width, int height);

// The processor's model name from /proc/cpuinfo ("unknown" elsewhere).
std::string cpuModel();

}  // namespace frep
