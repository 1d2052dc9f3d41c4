// frep::loadEnvironmentMap (declared in frep/scene/environment.h): the six cube-map faces
// px nx py ny pz nz (.png or .exr) of a folder, read through OpenImageIO as float RGB with
// row 0 at the top, values as stored (8-bit files scaled to 0..1, no transfer curve).
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "frep/scene/environment.h"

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
}  // namespace

EnvironmentMap loadEnvironmentMap(const std::string& folder) {
  static const char* kFaces[6] = {"px", "nx", "py", "ny", "pz", "nz"};
  const std::filesystem::path dir(folder);
  if (!std::filesystem::is_directory(dir))
    throw std::runtime_error(folder + ": environment folder not found");
  EnvironmentMap env;
  for (int f = 0; f < 6; ++f) {
    const std::string path = faceFile(dir, kFaces[f]);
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
