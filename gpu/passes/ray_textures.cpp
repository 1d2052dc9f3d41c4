// RGBA32F render targets shared between passes.
#include "gpu/passes/ray_textures.h"

#include <cstring>

namespace frep::gpu {

RayTextures::~RayTextures() { clear(); }

void RayTextures::clear() {
  for (auto& [name, tex] : textures_) glDeleteTextures(1, &tex);
  textures_.clear();
}

void RayTextures::resize(int width, int height) {
  if (width == width_ && height == height_) return;
  clear();
  width_ = width;
  height_ = height;
}

GLuint RayTextures::get(const std::string& name) {
  auto it = textures_.find(name);
  if (it != textures_.end()) return it->second;
  GLuint tex = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &tex);
  glTextureStorage2D(tex, 1, GL_RGBA32F, width_, height_);
  glTextureParameteri(tex, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(tex, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTextureParameteri(tex, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(tex, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  checkGl("creating an RGBA32F texture");
  textures_[name] = tex;
  return tex;
}

std::vector<float> RayTextures::readTopDown(const std::string& name) {
  GLuint tex = get(name);
  size_t row = static_cast<size_t>(width_) * 4;
  std::vector<float> gl(row * height_), out(row * height_);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTextureImage(tex, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(gl.size() * sizeof(float)),
                    gl.data());
  checkGl("reading back a texture");
  for (int y = 0; y < height_; ++y)
    std::memcpy(&out[row * y], &gl[row * (height_ - 1 - y)], row * sizeof(float));
  return out;
}

}  // namespace frep::gpu
