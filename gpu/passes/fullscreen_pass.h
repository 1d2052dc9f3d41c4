// The driver every pass shares: draw the full-screen triangle with a pass's program into an FBO
// whose colour attachments are the pass's output textures, reading its inputs as samplers.
// Long frames are split into tiles (scissor rects, glFinish after each) so that no single draw
// runs long enough for a real GPU driver's watchdog to kill it.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "gpu/gl.h"
#include "gpu/passes/shader_program.h"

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

  // tile <= 0: one draw for the whole frame.
  void run(const std::vector<PassInput>& inputs, const std::vector<GLuint>& outputs, int width,
           int height, int tile);

 private:
  std::string name_;
  ShaderProgram program_;
  GLuint vao_ = 0, fbo_ = 0;
};

}  // namespace frep::gpu
