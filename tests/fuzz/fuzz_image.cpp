// libFuzzer: the image loaders of `frep compare` (EXR) and of the environment map and
// readImage (PNG and whatever OpenImageIO reads). Any bytes are an image or an error.
#include <unistd.h>

#include <cstdio>
#include <string>

#include "image/environment_loader.h"
#include "image/image_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string dir = [] {
    char t[] = "/tmp/frep_fuzz_image.XXXXXX";
    return std::string(mkdtemp(t));
  }();
  // The first byte picks the file type the loaders see by name.
  const char* ext = size && (data[0] & 1) ? ".exr" : ".png";
  std::string path = dir + "/in" + ext;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    if (ext[1] == 'e') (void)frep::readExr(path);
  } catch (const frep::ImageError&) {
  }
  try {
    (void)frep::readImage(path);
  } catch (const frep::ImageError&) {
  }
  try {
    (void)frep::loadEnvironmentMap(path);
  } catch (const std::exception&) {
  }
  return 0;
}
