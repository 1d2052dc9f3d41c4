// The driver every pass shares: draw the full-screen triangle with a pass's program into an FBO
// whose colour attachments are the pass's output textures, reading its inputs as samplers.
// Long frames are split into tiles (scissor rects, glFinish after each) so that no single draw
// runs long enough for a real GPU driver's watchdog to kill it; with a budget, each tile is
// timed (GL_TIME_ELAPSED) and the tile size follows the measured cost (tile_schedule.h).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "gpu/gl.h"
#include "gpu/passes/shader_program.h"
#include "gpu/passes/tile_schedule.h"

namespace frep::gpu {

struct PassInput {
  const char* sampler;  // uniform sampler2D name in the pass
  GLuint texture;
};

class FullScreenPass {
 public:
  FullScreenPass(std::string name, const hfc::GlslModel& model, const std::string& defines = "",
                 const IncludeAliases& aliases = {});
  ~FullScreenPass();
  FullScreenPass(const FullScreenPass&) = delete;
  FullScreenPass& operator=(const FullScreenPass&) = delete;

  const std::string& name() const { return name_; }
  ShaderProgram& program() { return program_; }

  // tile <= 0: one draw for the whole frame. budgetMs > 0: tiles start at `tile` pixels a side
  // (or the size this pass measured in its last frame) and adapt so that each submission takes
  // about half the budget; <= 0: fixed tiles of `tile`.
  void run(const std::vector<PassInput>& inputs, const std::vector<GLuint>& outputs, int width,
           int height, int tile, double budgetMs = 0);
  // The submissions (tiles) of the last run and the longest one's GPU time in ms (0 when
  // untimed).
  int lastSubmissions() const { return submissions_; }
  double lastLongestMs() const { return longestMs_; }

 private:
  std::string name_;
  ShaderProgram program_;
  GLuint vao_ = 0, fbo_ = 0, query_ = 0;
  int learnedSide_ = 0;  // the adaptive tile side at the end of the last run (0: none yet)
  int submissions_ = 0;
  double longestMs_ = 0;
};

}  // namespace frep::gpu
