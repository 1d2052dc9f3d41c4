// readFloatPixels: bounded pixel reads through OpenImageIO.
#include "image/oiio_pixels.h"

#include <algorithm>
#include <cstring>
#include <fstream>

#include "image/decode_budget.h"
#include "image/image_io.h"
#include "image/png_check.h"

namespace frep {

namespace {

// Decodes the last row (or the last row of tiles) into a scratch buffer; false on failure.
bool lastRowDecodes(OIIO::ImageInput& in, const OIIO::ImageSpec& spec) {
  const int ch = spec.nchannels;
  const int yEnd = spec.y + spec.height;
  if (spec.tile_width <= 0) {
    std::vector<float> row(static_cast<size_t>(spec.width) * ch);
    return in.read_scanlines(0, 0, yEnd - 1, yEnd, 0, 0, ch, OIIO::TypeDesc::FLOAT, row.data());
  }
  const int th = std::max(spec.tile_height, 1), td = std::max(spec.tile_depth, 1);
  const int yBegin = spec.y + (spec.height - 1) / th * th;
  const int xEnd = std::min(spec.x + spec.tile_width, spec.x + spec.width);
  std::vector<float> tile(static_cast<size_t>(xEnd - spec.x) * (yEnd - yBegin) * td * ch);
  return in.read_tiles(0, 0, spec.x, xEnd, yBegin, yEnd, spec.z, spec.z + td, 0, ch,
                       OIIO::TypeDesc::FLOAT, tile.data());
}

}  // namespace

std::unique_ptr<OIIO::ImageInput> openPngOrExr(const std::string& path, const std::string& what) {
  const std::string where = path + ": cannot read " + what + ": ";
  // The signature, and for a PNG its IHDR chunk: length, "IHDR", width, height (big-endian),
  // bit depth, colour type.
  unsigned char head[26] = {};
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ImageError(where + "cannot open the file");
  file.read(reinterpret_cast<char*>(head), sizeof head);
  const auto got = static_cast<size_t>(file.gcount());
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  static const unsigned char kExr[4] = {0x76, 0x2f, 0x31, 0x01};
  const char* format = nullptr;
  if (got == sizeof head && std::memcmp(head, kPng, 8) == 0 &&
      std::memcmp(head + 12, "IHDR", 4) == 0) {
    auto be32 = [&](int at) {
      return (long long)head[at] << 24 | head[at + 1] << 16 | head[at + 2] << 8 | head[at + 3];
    };
    // Grey, -, RGB, palette (RGB), grey + alpha, -, RGBA.
    static const int kChannels[7] = {1, 1, 3, 3, 2, 1, 4};
    const int channels = head[25] < 7 ? kChannels[head[25]] : 4;
    // The libpng check decodes to 8-bit RGBA, the read to float: the larger, 16 per pixel.
    checkDecodedSize(path, what, be32(16), be32(20), channels, 4 * sizeof(float));
    if (std::string bad = pngProblem(path); !bad.empty()) throw ImageError(where + bad);
    format = "png";
  } else if (got >= 4 && std::memcmp(head, kExr, 4) == 0) {
    format = "openexr";
  } else {
    throw ImageError(where + "not a PNG or EXR file (frep reads images in those two formats)");
  }
  auto in = OIIO::ImageInput::create(format);
  OIIO::ImageSpec spec;
  if (!in || !in->open(path, spec))
    throw ImageError(where + (in ? in->geterror() : OIIO::geterror()));
  return in;
}

std::vector<float> readFloatPixels(OIIO::ImageInput& in, const std::string& path,
                                   const std::string& what) {
  const OIIO::ImageSpec& spec = in.spec();
  const std::string where = path + ": cannot read " + what + ": ";
  if (spec.deep) throw ImageError(where + "deep images are not supported");
  if (spec.nchannels <= 0 || spec.depth != 1)
    throw ImageError(where + "not a 2D image with channels");
  const size_t bytesPerPixel = sizeof(float) * static_cast<size_t>(spec.nchannels);
  checkDecodedSize(path, what, spec.width, spec.height, spec.nchannels, bytesPerPixel);
  if (decodedBytes(spec.width, spec.height, bytesPerPixel) > kProbeAboveBytes &&
      !lastRowDecodes(in, spec))
    throw ImageError(where + "its last row does not decode: " + in.geterror());
  std::vector<float> px(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in.read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()))
    throw ImageError(where + in.geterror());
  return px;
}

}  // namespace frep
