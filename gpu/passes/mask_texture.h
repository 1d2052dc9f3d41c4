// The prune mask (hfc::PruneMask) as a GL texture: one RGBA32UI texel per sign-grid cell of a
// 3D texture, read with texelFetch by gpu/shaders/root_approx_guarded.glsl, and the uniforms
// that map a point to its cell.
#pragma once

#include "gpu/gl.h"
#include "gpu/passes/shader_program.h"
#include "hfc/methods/prune_mask.h"

namespace frep::gpu {

class MaskTexture {
 public:
  MaskTexture() = default;
  ~MaskTexture();
  MaskTexture(const MaskTexture&) = delete;
  MaskTexture& operator=(const MaskTexture&) = delete;

  // Replaces the texture with this mask's words (an empty mask: one cell of zeros).
  void upload(const hfc::PruneMask& mask);
  GLuint id() const { return tex_; }
  // Binds the texture to `unit` and sets the pass's hf_mask* uniforms.
  void bind(const ShaderProgram& p, int unit) const;

 private:
  GLuint tex_ = 0;
  int dims_[3] = {1, 1, 1};
  float lo_[3] = {0, 0, 0}, inv_[3] = {1, 1, 1}, cell_[3] = {1, 1, 1};
};

}  // namespace frep::gpu
