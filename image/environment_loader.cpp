// frep::loadEnvironmentMap (image/environment_loader.h): the six cube-map faces
// px nx py ny pz nz (.png or .exr) of a folder, or one image holding all six (a 6:1 strip or
// a 4:3 cross), read through OpenImageIO as float RGB with row 0 at the top, values as
// stored (8-bit files scaled to 0..1, no transfer curve).
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "image/environment_loader.h"
#include "image/png_check.h"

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

// Reads a whole image as float RGB (row 0 at the top); width and height out.
std::vector<float> readRgb(const std::string& path, int& width, int& height, const char* what) {
  if (std::string bad = pngProblem(path); !bad.empty())
    throw std::runtime_error(path + ": cannot read " + what + ": " + bad);
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error(path + ": cannot read " + what + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width, height = spec.height;
  const int ch = spec.nchannels;
  if (width <= 0 || height <= 0 || ch <= 0)
    throw std::runtime_error(path + ": " + what + " has no pixels");
  std::vector<float> px(static_cast<size_t>(width) * height * ch);
  if (!in->read_image(0, 0, 0, ch, OIIO::TypeDesc::FLOAT, px.data()))
    throw std::runtime_error(path + ": cannot read " + what + ": " + in->geterror());
  in->close();
  std::vector<float> rgb(static_cast<size_t>(width) * height * 3);
  for (size_t i = 0; i < static_cast<size_t>(width) * height; ++i)
    for (int k = 0; k < 3; ++k) rgb[3 * i + k] = px[i * ch + std::min(k, ch - 1)];
  return rgb;
}

// One image holding all six faces: a 6:1 strip (px nx py ny pz nz, left to right) or the
// 4:3 horizontal cross (row 1: nx pz px nz; py above pz, ny below it), each face oriented
// as cubeFace() reads it, which is how the cross unfolds the box seen from inside.
EnvironmentMap loadEnvironmentImage(const std::string& path) {
  int w, h;
  const std::vector<float> rgb = readRgb(path, w, h, "environment image");
  EnvironmentMap env;
  int cell[6][2];  // face -> (column, row) in units of the face size
  if (w == 6 * h) {
    env.size = h;
    for (int f = 0; f < 6; ++f) cell[f][0] = f, cell[f][1] = 0;
  } else if (3 * w == 4 * h && w % 4 == 0) {
    env.size = w / 4;
    const int layout[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
    for (int f = 0; f < 6; ++f) cell[f][0] = layout[f][0], cell[f][1] = layout[f][1];
  } else {
    throw std::runtime_error(path + ": environment image is " + std::to_string(w) + "x" +
                             std::to_string(h) +
                             "; expected a 6:1 strip (px nx py ny pz nz) or a 4:3 cross");
  }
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
    if (std::string bad = pngProblem(path); !bad.empty())
      throw std::runtime_error(path + ": cannot read environment face: " + bad);
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw std::runtime_error(path + ": cannot read environment face: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width != spec.height || spec.width <= 0)
      throw std::runtime_error(path + ": environment face is not square");
    if (f == 0) env.size = spec.width;
    if (spec.width != env.size)
      throw std::runtime_error(path + ": environment faces differ in size");
    const int ch = spec.nchannels;
    std::vector<float> px(static_cast<size_t>(env.size) * env.size * ch);
    if (!in->read_image(0, 0, 0, ch, OIIO::TypeDesc::FLOAT, px.data()))
      throw std::runtime_error(path + ": cannot read environment face: " + in->geterror());
    in->close();
    std::vector<float>& out = env.faces[f];
    out.resize(static_cast<size_t>(env.size) * env.size * 3);
    for (size_t i = 0; i < static_cast<size_t>(env.size) * env.size; ++i)
      for (int k = 0; k < 3; ++k) out[3 * i + k] = px[i * ch + std::min(k, ch - 1)];
  }
  return env;
}

}  // namespace frep
