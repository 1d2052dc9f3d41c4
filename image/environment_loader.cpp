// frep::loadEnvironmentMap (image/environment_loader.h): the six cube-map faces
// px nx py ny pz nz (.png or .exr) of a folder, or one image holding all six (a 6:1 strip or
// a 4:3 cross), read through OpenImageIO as float RGB with row 0 at the top, values as
// stored (8-bit files scaled to 0..1, no transfer curve).
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "image/environment_loader.h"
#include "image/oiio_pixels.h"

namespace frep {

namespace {
std::string faceFile(const std::filesystem::path& dir, const char* name) {
  for (const char* ext : {".png", ".exr", ".PNG", ".EXR"}) {
    std::filesystem::path p = dir / (std::string(name) + ext);
    if (std::filesystem::exists(p)) return p.string();
  }
  throw std::runtime_error((dir / (std::string(name) + ".png")).string() +
                           ": environment face missing (expected px nx py ny pz nz .png or .exr)");
}

// Float RGB (row 0 at the top) of an open image whose spec the caller has checked.
std::vector<float> readRgb(OIIO::ImageInput& in, const std::string& path, const char* what) {
  const int ch = in.spec().nchannels;
  const size_t n = static_cast<size_t>(in.spec().width) * in.spec().height;
  const std::vector<float> px = readFloatPixels(in, path, what);
  in.close();
  std::vector<float> rgb(n * 3);
  for (size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) rgb[3 * i + k] = px[i * ch + std::min(k, ch - 1)];
  return rgb;
}

// One image holding all six faces: a 6:1 strip (px nx py ny pz nz, left to right) or the
// 4:3 horizontal cross (row 1: nx pz px nz; py above pz, ny below it), each face oriented
// as cubeFace() reads it, which is how the cross unfolds the box seen from inside.
EnvironmentMap loadEnvironmentImage(const std::string& path) {
  auto in = openPngOrExr(path, "environment image");
  const int w = in->spec().width, h = in->spec().height;
  const long long w64 = w, h64 = h;
  EnvironmentMap env;
  int cell[6][2];  // face -> (column, row) in units of the face size
  if (w > 0 && w64 == 6 * h64) {
    env.size = h;
    for (int f = 0; f < 6; ++f) cell[f][0] = f, cell[f][1] = 0;
  } else if (w > 0 && 3 * w64 == 4 * h64 && w % 4 == 0) {
    env.size = w / 4;
    const int layout[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
    for (int f = 0; f < 6; ++f) cell[f][0] = layout[f][0], cell[f][1] = layout[f][1];
  } else {
    throw std::runtime_error(path + ": environment image is " + std::to_string(w) + "x" +
                             std::to_string(h) +
                             "; expected a 6:1 strip (px nx py ny pz nz) or a 4:3 cross");
  }
  const std::vector<float> rgb = readRgb(*in, path, "environment image");
  const int n = env.size;
  for (int f = 0; f < 6; ++f) {
    std::vector<float>& out = env.faces[f];
    out.resize(static_cast<size_t>(n) * n * 3);
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const size_t src = static_cast<size_t>(cell[f][1] * n + y) * w + (cell[f][0] * n + x);
        for (int k = 0; k < 3; ++k)
          out[3 * (static_cast<size_t>(y) * n + x) + k] = rgb[3 * src + k];
      }
  }
  return env;
}

}  // namespace

EnvironmentMap loadEnvironmentMap(const std::string& folder) {
  if (std::filesystem::is_regular_file(folder)) return loadEnvironmentImage(folder);
  static const char* kFaces[6] = {"px", "nx", "py", "ny", "pz", "nz"};
  const std::filesystem::path dir(folder);
  if (!std::filesystem::is_directory(dir))
    throw std::runtime_error(folder + ": environment folder or image not found");
  EnvironmentMap env;
  for (int f = 0; f < 6; ++f) {
    const std::string path = faceFile(dir, kFaces[f]);
    auto in = openPngOrExr(path, "environment face");
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width != spec.height || spec.width <= 0)
      throw std::runtime_error(path + ": environment face is not square");
    if (f == 0) env.size = spec.width;
    if (spec.width != env.size)
      throw std::runtime_error(path + ": environment faces differ in size");
    env.faces[f] = readRgb(*in, path, "environment face");
  }
  return env;
}

}  // namespace frep
