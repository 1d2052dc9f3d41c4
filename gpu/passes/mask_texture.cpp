// Uploading the prune mask as a 3D integer texture.
#include "gpu/passes/mask_texture.h"

#include <vector>

namespace frep::gpu {

MaskTexture::~MaskTexture() {
  if (tex_) glDeleteTextures(1, &tex_);
}

void MaskTexture::upload(const hfc::PruneMask& mask) {
  if (tex_) glDeleteTextures(1, &tex_);
  tex_ = 0;
  std::vector<uint32_t> zero(hfc::PruneMask::kWords, 0u);
  const uint32_t* data = mask.empty() ? zero.data() : mask.words().data();
  for (int a = 0; a < 3; ++a) {
    dims_[a] = mask.empty() ? 1 : mask.dims()[a];
    lo_[a] = mask.lo()[a];
    cell_[a] = mask.cellSize()[a];
    inv_[a] = 1.0f / cell_[a];
  }
  glCreateTextures(GL_TEXTURE_3D, 1, &tex_);
  glTextureStorage3D(tex_, 1, GL_RGBA32UI, dims_[0], dims_[1], dims_[2]);
  glTextureParameteri(tex_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(tex_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTextureSubImage3D(tex_, 0, 0, 0, 0, dims_[0], dims_[1], dims_[2], GL_RGBA_INTEGER,
                      GL_UNSIGNED_INT, data);
  checkGl("uploading the prune mask");
}

void MaskTexture::bind(const ShaderProgram& p, int unit) const {
  glBindTextureUnit(static_cast<GLuint>(unit), tex_);
  p.set("hf_maskTex", unit);
  const GLint lo = p.location("hf_maskLo"), inv = p.location("hf_maskInv"),
              cell = p.location("hf_maskCell"), dims = p.location("hf_maskDims");
  if (lo >= 0) glProgramUniform3fv(p.id(), lo, 1, lo_);
  if (inv >= 0) glProgramUniform3fv(p.id(), inv, 1, inv_);
  if (cell >= 0) glProgramUniform3fv(p.id(), cell, 1, cell_);
  if (dims >= 0) glProgramUniform3iv(p.id(), dims, 1, dims_);
}

}  // namespace frep::gpu
