// readFloatPixels: bounded pixel reads through OpenImageIO.
#include "image/oiio_pixels.h"

#include <algorithm>

#include "image/decode_budget.h"
#include "image/image_io.h"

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
