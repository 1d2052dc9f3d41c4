// Tiled full-screen draws into float textures.
#include "gpu/passes/fullscreen_pass.h"

#include <algorithm>

#include "render/renderer.h"

namespace frep::gpu {

FullScreenPass::FullScreenPass(std::string name, const hfc::GlslModel& model,
                               const std::string& defines, const IncludeAliases& aliases)
    : name_(std::move(name)), program_(name_ + ".frag.glsl", model, defines, aliases) {
  glCreateVertexArrays(1, &vao_);  // core profile: a VAO must be bound even without attributes
  glCreateFramebuffers(1, &fbo_);
}

FullScreenPass::~FullScreenPass() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteVertexArrays(1, &vao_);
}

void FullScreenPass::run(const std::vector<PassInput>& inputs, const std::vector<GLuint>& outputs,
                         int width, int height, int tile) {
  std::vector<GLenum> buffers;
  for (size_t i = 0; i < outputs.size(); ++i) {
    glNamedFramebufferTexture(fbo_, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i), outputs[i], 0);
    buffers.push_back(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i));
  }
  glNamedFramebufferDrawBuffers(fbo_, static_cast<GLsizei>(buffers.size()), buffers.data());
  GLenum status = glCheckNamedFramebufferStatus(fbo_, GL_DRAW_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw RenderError("GPU pass '" + name_ + "': framebuffer incomplete (" +
                      std::to_string(status) + ")");

  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_);
  glUseProgram(program_.id());
  for (size_t i = 0; i < inputs.size(); ++i) {
    glBindTextureUnit(static_cast<GLuint>(i), inputs[i].texture);
    program_.set(inputs[i].sampler, static_cast<int>(i));
  }
  glBindVertexArray(vao_);
  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  if (tile <= 0) tile = std::max(width, height);
  glEnable(GL_SCISSOR_TEST);
  for (int y = 0; y < height; y += tile) {
    for (int x = 0; x < width; x += tile) {
      glScissor(x, y, std::min(tile, width - x), std::min(tile, height - y));
      glDrawArrays(GL_TRIANGLES, 0, 3);
      glFinish();
    }
  }
  glDisable(GL_SCISSOR_TEST);
  glBindVertexArray(0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  checkGl(("GPU pass " + name_).c_str());
}

}  // namespace frep::gpu
