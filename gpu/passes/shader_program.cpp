// Compiling and linking a pass with the model prepended; logs mapped back to the .hf lines.
#include "gpu/passes/shader_program.h"

#include "gpu/shader_sources.h"
#include "render/renderer.h"

namespace frep::gpu {

namespace {

int countLines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

std::string infoLog(GLuint object, bool program) {
  GLint len = 0;
  if (program)
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &len);
  else
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &len);
  std::string log(len > 0 ? len : 1, '\0');
  if (program)
    glGetProgramInfoLog(object, len, nullptr, log.data());
  else
    glGetShaderInfoLog(object, len, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

GLuint compile(GLenum type, const std::string& src, const std::string& pass,
               const hfc::GlslModel& model, int firstLine) {
  GLuint s = glCreateShader(type);
  const char* text = src.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::string log = infoLog(s, false);
    glDeleteShader(s);
    throw RenderError(shaderFailureMessage(pass, model, log, firstLine));
  }
  return s;
}

}  // namespace

std::string shaderFailureMessage(const std::string& pass, const hfc::GlslModel& model,
                                 const std::string& log, int firstLine) {
  std::string mapped = hfc::mapShaderLog(model, log, firstLine);
  while (!mapped.empty() && mapped.back() == '\n') mapped.pop_back();
  return (model.file.empty() ? std::string("model") : model.file) +
         ": the GLSL for this model failed to compile in GPU pass '" + pass + "':\n" + mapped;
}

ShaderProgram::ShaderProgram(const std::string& pass, const hfc::GlslModel& model,
                             const std::string& defines, const IncludeAliases& aliases) {
  std::string preamble = "#version 450 core\n" + constantsPrelude() + defines;
  if (!preamble.empty() && preamble.back() != '\n') preamble += '\n';
  int firstLine = countLines(preamble) + 1;
  std::string code = model.code;
  if (!code.empty() && code.back() != '\n') code += '\n';
  std::string frag = preamble + code + shaderSource(pass, aliases);
  std::string vert = "#version 450 core\n" + shaderSource("fullscreen.vert.glsl");
  hfc::GlslModel none;
  GLuint vs = compile(GL_VERTEX_SHADER, vert, "fullscreen.vert", none, 1);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, frag, pass, model, firstLine);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    std::string log = infoLog(id_, true);
    glDeleteProgram(id_);
    id_ = 0;
    throw RenderError(shaderFailureMessage(pass, model, log, firstLine));
  }
}

ShaderProgram::~ShaderProgram() {
  if (id_) glDeleteProgram(id_);
}

void ShaderProgram::set(const char* name, int v) const {
  GLint l = location(name);
  if (l >= 0) glProgramUniform1i(id_, l, v);
}
void ShaderProgram::set(const char* name, float v) const {
  GLint l = location(name);
  if (l >= 0) glProgramUniform1f(id_, l, v);
}
void ShaderProgram::set(const char* name, const Vec3& v) const {
  GLint l = location(name);
  if (l >= 0) glProgramUniform3fv(id_, l, 1, glm::value_ptr(v));
}
void ShaderProgram::setArray1(const char* name, const float* v, int count) const {
  GLint l = location(name);
  if (l >= 0 && count > 0) glProgramUniform1fv(id_, l, count, v);
}
void ShaderProgram::setArray3(const char* name, const Vec3* v, int count) const {
  GLint l = location(name);
  if (l >= 0 && count > 0) glProgramUniform3fv(id_, l, count, glm::value_ptr(*v));
}

}  // namespace frep::gpu
