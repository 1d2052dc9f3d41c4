// Uploading cube-map faces as a 2D array texture.
#include "gpu/passes/environment_texture.h"

#include <vector>

namespace frep::gpu {

EnvironmentTexture::~EnvironmentTexture() {
  if (tex_) glDeleteTextures(1, &tex_);
}

void EnvironmentTexture::upload(const EnvironmentMap& env) {
  if (tex_) glDeleteTextures(1, &tex_);
  tex_ = 0;
  size_ = env.empty() ? 0 : env.size;
  const int n = env.empty() ? 1 : env.size;
  glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &tex_);
  glTextureStorage3D(tex_, 1, GL_RGB32F, n, n, 6);
  glTextureParameteri(tex_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(tex_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  std::vector<float> zero(3, 0.0f);
  for (int f = 0; f < 6; ++f) {
    // Face rows top-down go to layer rows 0.. in order: texelFetch's y is the image row.
    const float* data = env.empty() ? zero.data() : env.faces[f].data();
    glTextureSubImage3D(tex_, 0, 0, 0, f, n, n, 1, GL_RGB, GL_FLOAT, data);
  }
  checkGl("uploading the environment map");
}

}  // namespace frep::gpu
