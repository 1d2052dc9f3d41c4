// A hand-written model for the GPU tests that must not depend on the compiler: a sphere of
// radius a[1] centred at (0, a[2], 0) (f = r^2 - |p - c|^2, inside f >= 0), optionally coloured red
// through s[1..3].
#pragma once

#include <cmath>
#include <string>

#include "hfc/glsl/glsl_emitter.h"
#include "render/camera.h"

namespace frep::gpu::test {

inline hfc::GlslModel sphereGlsl(bool coloured = false) {
  hfc::GlslModel m;
  m.file = "sphere.hf";
  m.code = std::string("#define HF_A_DIM 2\n") +
           (coloured ? "#define HF_S_DIM 3\n" : "#define HF_S_DIM 1\n") +
           "uniform float hf_a[HF_A_DIM];\n"
           "bool hf_loop_cap_hit = false;\n"
           "float hf_value(vec3 p) {\n"
           "  vec3 q = p - vec3(0.0, hf_a[1], 0.0);\n"
           "  return hf_a[0] * hf_a[0] - dot(q, q);\n"
           "}\n"
           "\n"
           "void hf_attrs(vec3 p, out float s[HF_S_DIM]) {\n" +
           (coloured ? "  s[0] = 1.0; s[1] = 0.0; s[2] = 0.0;\n" : "  s[0] = 0.0;\n") +
           "}\n"
           "vec4 hf_gradient(vec3 p) { return vec4(-2.0 * (p - vec3(0.0, hf_a[1], 0.0)), "
           "hf_value(p)); }\n";
  int lines = 0;
  for (char c : m.code) lines += c == '\n';
  m.lineMap.assign(lines, 2);  // every line "comes from" sphere.hf:2
  return m;
}

// Closed-form first hit of the primary ray through pixel (px, py) on the sphere of radius r centred
// at (0, cy, 0); false on a miss. *disc: the discriminant (small near the silhouette).
inline bool sphereHit(const Scene& s, float r, float cy, int px, int py, float* t, Vec3* n,
                      float* disc) {
  CameraFrame f = cameraFrame(s);
  Vec3 d = primaryDirection(f, px, py, s.width, s.height);
  Vec3 o = f.eye - Vec3{0, cy, 0};
  // In double: the eye is far from the sphere and b^2 - c cancels.
  double od = 0, oo = 0, dd = 0;
  for (int k = 0; k < 3; ++k) {
    od += double(o[k]) * d[k];
    oo += double(o[k]) * o[k];
    dd += double(d[k]) * d[k];
  }
  double b = od / dd, c = (oo - double(r) * r) / dd;
  double D = b * b - c;
  *disc = static_cast<float>(D);
  if (D < 0) return false;
  double tt = -b - std::sqrt(D);
  *t = static_cast<float>(tt);
  double p[3], len = 0;
  for (int k = 0; k < 3; ++k) {
    p[k] = double(o[k]) + tt * d[k];
    len += p[k] * p[k];
  }
  len = std::sqrt(len);
  for (int k = 0; k < 3; ++k) (*n)[k] = static_cast<float>(p[k] / len);
  return true;
}

}  // namespace frep::gpu::test
