// The memory a render will take, estimated before anything is allocated, against what the
// machine can give (render/available_memory.h). A render past it is refused with both
// numbers in the message.
#pragma once

#include <cstddef>
#include <string>

#include "render/available_memory.h"
#include "render/scene.h"

namespace frep {

// Host bytes per pixel of a frame: its layers (colour 4, depth, normal 3, hit, steps: 10
// floats), the 8-bit copy and encoded image a PNG write makes, and the renderers' per-pixel
// scratch (read-back on the GPU, secondary-ray state on the CPU), rounded up.
constexpr size_t kHostBytesPerPixel = 56;

// The estimate for a width x height frame of the scene (host memory).
size_t renderMemoryEstimate(const Scene& scene);

// Throws AppError "a WxH render needs about X GiB of memory (N bytes per pixel); only Y GiB
// are available (...): use a smaller --size" when the estimate is over what is available.
void checkRenderMemory(const Scene& scene);

}  // namespace frep
