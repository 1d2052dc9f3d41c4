// renderMemoryEstimate and checkRenderMemory.
#include "app/memory_budget.h"

#include <sstream>
#include <string>

#include "app/app_error.h"
#include "render/available_memory.h"

namespace frep {

size_t renderMemoryEstimate(const Scene& scene) {
  return static_cast<size_t>(scene.width) * static_cast<size_t>(scene.height) * kHostBytesPerPixel;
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
