// Uniform upload for one scene.
#include "gpu/passes/scene_uniforms.h"

#include <algorithm>
#include <vector>

#include "render/camera.h"
#include "render/constants.h"

namespace frep::gpu {

void setSceneUniforms(const ShaderProgram& p, const Scene& s) {
  CameraFrame f = cameraFrame(s);
  GLint size = p.location("u_size");
  if (size >= 0) glProgramUniform2i(p.id(), size, s.width, s.height);
  const PixelWindow w = renderWindow(s);
  GLint window = p.location("u_window");
  if (window >= 0) glProgramUniform4i(p.id(), window, w.x, w.y, w.width, w.height);
  p.set("u_eye", f.eye);
  p.set("u_forward", f.forward);
  p.set("u_right", f.right);
  p.set("u_up", f.up);
  p.set("u_tanHalfFov", f.tanHalfFov);
  p.set("u_aspect", f.aspect);
  p.set("u_boxMin", s.boxMin);
  p.set("u_boxMax", s.boxMax);

  p.set("u_step", s.method.step);
  p.set("u_tol", s.method.tolerance);
  p.set("u_maxSteps", s.method.maxSteps);
  p.set("u_intervalStack", s.method.intervalStack);
  p.set("u_normalMode", s.method.normals == NormalMode::CentralDifference ? 1 : 0);

  const Material& m = s.material;
  p.set("u_matColor", m.color);
  p.set("u_ambient", m.ambient);
  p.set("u_diffuse", m.diffuse);
  p.set("u_specular", m.specular);
  p.set("u_shininess", m.shininess);
  int nl = std::min<int>(static_cast<int>(s.lights.size()), kMaxLights);
  std::vector<Vec3> pos, col;
  for (int i = 0; i < nl; ++i) {
    pos.push_back(s.lights[i].position);
    col.push_back(s.lights[i].color);
  }
  p.set("u_lightCount", nl);
  p.setArray3("u_lightPos", pos.data(), nl);
  p.setArray3("u_lightColor", col.data(), nl);
  p.set("u_background", s.background);
  p.set("u_backgroundTop", s.backgroundTop);

  GLint a = p.location("hf_a");
  if (a < 0) a = p.location("hf_a[0]");
  if (a >= 0) {
    GLint count = 0;
    // The declared length (hf_a[HF_A_DIM]); missing parameters are 0.
    GLuint index = GL_INVALID_INDEX;
    const char* name = "hf_a[0]";
    glGetUniformIndices(p.id(), 1, &name, &index);
    if (index != GL_INVALID_INDEX)
      glGetActiveUniformsiv(p.id(), 1, &index, GL_UNIFORM_SIZE, &count);
    std::vector<float> values(std::max(count, 1), 0.0f);
    for (size_t i = 0; i < values.size() && i < s.params.size(); ++i)
      values[i] = static_cast<float>(s.params[i]);
    glProgramUniform1fv(p.id(), a, static_cast<GLsizei>(values.size()), values.data());
  }
}

}  // namespace frep::gpu
