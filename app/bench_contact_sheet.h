// A contact sheet: frames side by side in one row (missing ones as a dark red tile), written
// as a PNG through OpenImageIO (image/image_io.h).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "render/frame.h"

namespace frep {

// All present frames must have the tile size width x height. Throws ImageError or
// std::invalid_argument.
void writeContactSheet(const std::vector<std::optional<Frame>>& tiles, int width, int height,
                       const std::string& path);

}  // namespace frep
