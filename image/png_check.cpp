// pngProblem: the PNG signature, then a full decode into a scratch buffer with libpng's
// simplified API (png_image), whose errors and warnings land in png_image::message.
#include "image/png_check.h"

#include <png.h>

#include <cstdio>
#include <memory>
#include <vector>

namespace frep {

std::string pngProblem(const std::string& path) {
  {
    std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    unsigned char sig[8];
    if (!f || std::fread(sig, 1, 8, f.get()) != 8 || png_sig_cmp(sig, 0, 8) != 0) return "";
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
