// Tiled full-screen draws into float textures.
#include "gpu/passes/fullscreen_pass.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "render/renderer.h"

namespace frep::gpu {

FullScreenPass::FullScreenPass(std::string name, const hfc::GlslModel& model,
                               const std::string& defines, const IncludeAliases& aliases)
    : name_(std::move(name)), program_(name_ + ".frag.glsl", model, defines, aliases) {
  glCreateVertexArrays(1, &vao_);  // core profile: a VAO must be bound even without attributes
  glCreateFramebuffers(1, &fbo_);
  glCreateQueries(GL_TIME_ELAPSED, 1, &query_);
}

FullScreenPass::~FullScreenPass() {
  glDeleteQueries(1, &query_);
  glDeleteFramebuffers(1, &fbo_);
  glDeleteVertexArrays(1, &vao_);
}

void FullScreenPass::run(const std::vector<PassInput>& inputs, const std::vector<GLuint>& outputs,
                         int width, int height, int tile, double budgetMs) {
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
  const bool adaptive = tile > 0 && budgetMs > 0;
  if (tile <= 0) tile = std::max(width, height);
  TileSchedule schedule(adaptive && learnedSide_ > 0 ? learnedSide_ : tile,
                        adaptive ? budgetMs : 0);
  submissions_ = 0;
  longestMs_ = 0;
  glEnable(GL_SCISSOR_TEST);
  // Rows of tiles: a row's height is the side when it starts, each tile's width the side then.
  for (int y = 0; y < height;) {
    const int h = std::min(schedule.side(), height - y);
    for (int x = 0; x < width;) {
      const int w = std::min(schedule.side(), width - x);
      glScissor(x, y, w, h);
      const auto start = std::chrono::steady_clock::now();
      if (adaptive) glBeginQuery(GL_TIME_ELAPSED, query_);
      glDrawArrays(GL_TRIANGLES, 0, 3);
      if (adaptive) glEndQuery(GL_TIME_ELAPSED);
      glFinish();
      ++submissions_;
      if (adaptive) {
        GLuint64 ns = 0;
        glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &ns);
        const double wallMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        // The GPU's own time, unless the driver's figure cannot be right (over the wall time
        // around the draw and glFinish, as a software driver's first query can read).
        double ms = static_cast<double>(ns) * 1e-6;
        if (!(ms > 0) || ms > wallMs) ms = wallMs;
        longestMs_ = std::max(longestMs_, ms);
        schedule.measured(static_cast<long>(w) * h, ms);
      }
      x += w;
    }
    y += h;
  }
  if (adaptive) learnedSide_ = schedule.side();
  if (std::getenv("FREP_GPU_TILES"))  // a debugging aid: the submissions and the longest
    std::fprintf(stderr, "frep gpu: pass %s: %d submissions, longest %.1f ms, next side %d\n",
                 name_.c_str(), submissions_, longestMs_, schedule.side());
  glDisable(GL_SCISSOR_TEST);
  glBindVertexArray(0);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  checkGl(("GPU pass " + name_).c_str());
}

}  // namespace frep::gpu
