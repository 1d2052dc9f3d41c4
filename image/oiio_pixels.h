// The one way image/ reads pixels through OpenImageIO: PNG and EXR files only, told apart by
// their signature (so no other format's reader, which may allocate a whole image when it
// opens, sees a crafted file), every channel as float, the header's size checked against
// memory first and, for large images, the last row decoded before the whole is allocated
// (image/decode_budget.h).
#pragma once

#include <OpenImageIO/imageio.h>

#include <memory>
#include <string>
#include <vector>

namespace frep {

// Opens a PNG (first decoded once by libpng, image/png_check.h) or an EXR file with that
// format's reader. Throws ImageError "PATH: cannot read WHAT: ..." for anything else.
std::unique_ptr<OIIO::ImageInput> openPngOrExr(const std::string& path, const std::string& what);

// All pixels of subimage 0 of `in`, rows top-down, spec().nchannels floats per pixel.
// Throws ImageError "PATH: cannot read WHAT: ..." on any failure.
std::vector<float> readFloatPixels(OIIO::ImageInput& in, const std::string& path,
                                   const std::string& what);

}  // namespace frep
