// PNG output and generic image input through OpenImageIO (its header is costly to compile:
// it is included here only), plus the extension dispatch of writeFrame.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "image/atomic_file.h"
#include "image/image_io.h"
#include "image/oiio_pixels.h"

namespace frep {

namespace {
std::string lowerExtension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}
}  // namespace

void writePng(const Frame& frame, const std::string& path) {
  size_t n = frame.pixels();
  if (frame.width <= 0 || frame.height <= 0 || frame.color.size() != 4 * n)
    throw ImageError(path + ": frame colour does not match its size");
  std::vector<unsigned char> rgb(3 * n);
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      float v = frame.color[4 * i + k];
      v = std::isfinite(v) ? std::clamp(v, 0.0f, 1.0f) : 0.0f;
      rgb[3 * i + k] = static_cast<unsigned char>(std::lround(v * 255.0f));
    }
  // Encoded in memory, then written with every write and the close checked: OpenImageIO's
  // own file output does not report a full disk, which left a truncated file in place.
  auto file = OIIO::ImageOutput::create("png");
  if (!file) throw ImageError(path + ": OpenImageIO has no PNG writer: " + OIIO::geterror());
  OIIO::Filesystem::IOVecOutput encoded;
  OIIO::ImageSpec spec(frame.width, frame.height, 3, OIIO::TypeDesc::UINT8);
  bool ok = file->set_ioproxy(&encoded) && file->open(path, spec) &&
            file->write_image(OIIO::TypeDesc::UINT8, rgb.data());
  std::string err = ok ? "" : file->geterror();
  ok = file->close() && ok;
  if (!ok) throw ImageError(path + ": cannot write PNG: " + (err.empty() ? file->geterror() : err));
  AtomicFile out(path);
  out.writeAll(encoded.buffer().data(), encoded.buffer().size());
  out.commit();
}

Image readImage(const std::string& path) {
  auto file = openPngOrExr(path, "image");
  Image img;
  img.width = file->spec().width;
  img.height = file->spec().height;
  img.channels = file->spec().nchannels;
  img.pixels = readFloatPixels(*file, path, "image");
  file->close();
  return img;
}

bool isSupportedOutput(const std::string& path) {
  std::string e = lowerExtension(path);
  return e == ".png" || e == ".exr";
}

void writeFrame(const Frame& frame, const std::string& path) {
  std::string e = lowerExtension(path);
  if (e == ".png") return writePng(frame, path);
  if (e == ".exr") return writeExr(frame, path);
  throw ImageError(path + ": unsupported output format (use .png or .exr)");
}

}  // namespace frep
