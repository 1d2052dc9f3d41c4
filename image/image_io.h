// Image files for frep: PNG (and any format OpenImageIO reads) and multi-layer EXR through
// OpenEXR. Every writer is atomic: it writes a temporary file in the target folder and renames
// it, so a failure never leaves a partial output file. Layers: docs/image_format.md.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "render/frame.h"

namespace frep {

struct ImageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A plain float image (rows top-down, `channels` interleaved values per pixel).
struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;
};

// 8-bit RGB PNG of frame.color: values written as they are ("plain", no transfer curve),
// clamped to 0..1, rounded to 0..255. Throws ImageError.
void writePng(const Frame& frame, const std::string& path);

// EXR with float channels R G B A, Z (depth), normal.X/Y/Z, hit.Y, steps.Y. Throws ImageError.
void writeExr(const Frame& frame, const std::string& path);

// Reads an EXR written by writeExr (or any EXR with at least R G B; missing layers are left
// at their Frame defaults: depth +inf, normal 0, hit 0, steps 0). Throws ImageError.
Frame readExr(const std::string& path);

// By extension: .png -> writePng, .exr -> writeExr; anything else throws ImageError.
void writeFrame(const Frame& frame, const std::string& path);
bool isSupportedOutput(const std::string& path);

// A PNG or EXR image, as float (8-bit files scaled to 0..1). Throws ImageError.
Image readImage(const std::string& path);

}  // namespace frep
