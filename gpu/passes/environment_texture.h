// The environment as a GL texture: the six cube-map faces (frep::EnvironmentMap) as the layers
// of an RGB32F 2D array texture, read with texelFetch by gpu/shaders/environment.glsl. An empty
// map (procedural environment) still gets a 1x1 texture so that the sampler has a texture of
// its type bound.
#pragma once

#include "gpu/gl.h"
#include "render/environment.h"

namespace frep::gpu {

class EnvironmentTexture {
 public:
  EnvironmentTexture() = default;
  ~EnvironmentTexture();
  EnvironmentTexture(const EnvironmentTexture&) = delete;
  EnvironmentTexture& operator=(const EnvironmentTexture&) = delete;

  // Replaces the texture with these faces (size 0: the 1x1 placeholder).
  void upload(const EnvironmentMap& env);
  GLuint id() const { return tex_; }
  int size() const { return size_; }  // 0: procedural

 private:
  GLuint tex_ = 0;
  int size_ = 0;
};

}  // namespace frep::gpu
