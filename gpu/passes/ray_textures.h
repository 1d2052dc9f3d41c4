// The per-pixel data the passes hand each other (paper Figure 2: "data is transferred between
// shaders through the texture memory"): named RGBA32F textures of the frame size, made on
// first use. Primary rays use "hit" and "normal" (32 bytes/pixel) and "color" (16 bytes/pixel);
// secondary-ray passes add their own names between first_hit and shade.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "gpu/gl.h"

namespace frep::gpu {

class RayTextures {
 public:
  RayTextures() = default;
  ~RayTextures();
  RayTextures(const RayTextures&) = delete;
  RayTextures& operator=(const RayTextures&) = delete;

  // Drops every texture when the size changes.
  void resize(int width, int height);
  // The texture of that name (RGBA32F, nearest filtering), created on first use.
  GLuint get(const std::string& name);
  // Reads a texture back as RGBA floats, rows top-down (GL rows are bottom-up).
  std::vector<float> readTopDown(const std::string& name);

  int width() const { return width_; }
  int height() const { return height_; }
  size_t bytesPerPixel() const { return textures_.size() * 16; }

 private:
  void clear();
  int width_ = 0, height_ = 0;
  std::map<std::string, GLuint> textures_;
};

}  // namespace frep::gpu
