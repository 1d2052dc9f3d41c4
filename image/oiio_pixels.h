// The one way image/ reads pixels through OpenImageIO: every channel as float, the header's
// size checked against memory first and, for large images, the last row decoded before the
// whole is allocated (image/decode_budget.h).
#pragma once

#include <OpenImageIO/imageio.h>

#include <string>
#include <vector>

namespace frep {

// All pixels of subimage 0 of `in`, rows top-down, spec().nchannels floats per pixel.
// Throws ImageError "PATH: cannot read WHAT: ..." on any failure.
std::vector<float> readFloatPixels(OIIO::ImageInput& in, const std::string& path,
                                   const std::string& what);

}  // namespace frep
