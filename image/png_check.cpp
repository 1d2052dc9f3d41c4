// pngProblem: the PNG signature, a walk over the chunk headers (no chunk may claim more bytes
// than the file holds: libpng allocates a chunk's claimed length before it reads it), then a
// full decode into a scratch buffer with libpng's simplified API (png_image), whose errors
// and warnings land in png_image::message.
#include "image/png_check.h"

#include <png.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace frep {

namespace {

// "" when every chunk up to IEND lies inside the file; else which chunk claims too much.
// `f` is just past the signature.
std::string chunkProblem(FILE* f) {
  if (std::fseek(f, 0, SEEK_END) != 0) return "";
  const long size = std::ftell(f);
  long at = 8;
  while (at + 12 <= size) {
    unsigned char h[8];
    if (std::fseek(f, at, SEEK_SET) != 0 || std::fread(h, 1, 8, f) != 8) return "";
    const unsigned long length = (unsigned long)h[0] << 24 | h[1] << 16 | h[2] << 8 | h[3];
    const std::string type(reinterpret_cast<const char*>(h + 4), 4);
    if (length > 0x7fffffffUL || static_cast<unsigned long>(size - at - 12) < length)
      return "chunk '" + type + "' at byte " + std::to_string(at) + " claims " +
             std::to_string(length) + " bytes, past the end of the " + std::to_string(size) +
             "-byte file";
    if (type == "IEND") return "";
    at += 12 + static_cast<long>(length);
  }
  return "";  // a file cut short between chunks: libpng reports it
}

}  // namespace

std::string pngProblem(const std::string& path) {
  {
    std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    unsigned char sig[8];
    if (!f || std::fread(sig, 1, 8, f.get()) != 8 || png_sig_cmp(sig, 0, 8) != 0) return "";
    if (std::string bad = chunkProblem(f.get()); !bad.empty()) return bad;
  }
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    std::string m = image.message;
    png_image_free(&image);
    return m.empty() ? "not a readable PNG" : m;
  }
  image.format = PNG_FORMAT_RGBA;
  std::vector<unsigned char> pixels(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, pixels.data(), 0, nullptr)) {
    std::string m = image.message;
    png_image_free(&image);
    return m.empty() ? "not a readable PNG" : m;
  }
  return "";
}

}  // namespace frep
