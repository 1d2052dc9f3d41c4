// One linked GL program: the full-screen vertex shader and a pass's fragment shader, with the
// model's GLSL (hfc::emitGlsl) prepended. Compile and link failures become frep::RenderError
// with the driver log rewritten to the .hf lines (hfc::mapShaderLog).
#pragma once

#include <string>

#include "gpu/gl.h"
#include "gpu/shader_sources.h"
#include "hfc/glsl/glsl_emitter.h"
#include "render/vec.h"

namespace frep::gpu {

class ShaderProgram {
 public:
  // pass: embedded fragment file, e.g. "first_hit.frag.glsl"; defines: extra "#define" lines.
  ShaderProgram(const std::string& pass, const hfc::GlslModel& model,
                const std::string& defines = "", const IncludeAliases& aliases = {});
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  GLuint id() const { return id_; }
  GLint location(const char* name) const { return glGetUniformLocation(id_, name); }
  // Setters that ignore uniforms the compiler removed (location -1).
  void set(const char* name, int v) const;
  void set(const char* name, float v) const;
  void set(const char* name, const Vec3& v) const;
  void setArray1(const char* name, const float* v, int count) const;
  void setArray3(const char* name, const Vec3* v, int count) const;

 private:
  GLuint id_ = 0;
};

// The message for a failed compile: names the pass and the model, with the mapped log.
std::string shaderFailureMessage(const std::string& pass, const hfc::GlslModel& model,
                                 const std::string& log, int firstLine);

}  // namespace frep::gpu
