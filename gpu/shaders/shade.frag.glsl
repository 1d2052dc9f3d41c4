// The last pass: reads the ray data of the passes before it and writes the pixel colour
// (RGBA32F, 16 bytes per pixel). Colour from the model's s[1..3] when it has them.
#include "common.glsl"
#include "shading.glsl"

uniform sampler2D u_hitTex;     // first_hit o_hit
uniform sampler2D u_normalTex;  // first_hit o_normal

layout(location = 0) out vec4 o_color;

void main() {
  ivec2 g = ivec2(gl_FragCoord.xy);
  vec3 d = primaryDirection(pixelCoord());
  vec4 hit = texelFetch(u_hitTex, g, 0);
  if (hit.w < 0.0) {
    o_color = vec4(backgroundColor(d), 1.0);
    return;
  }
  vec3 n = texelFetch(u_normalTex, g, 0).xyz;
  vec3 base = u_matColor;
#if HF_S_DIM >= 3
  float s[HF_S_DIM];
  hf_attrs(hit.xyz, s);
  base = clampColor(vec3(s[0], s[1], s[2]));
#endif
  o_color = vec4(shadeBlinnPhong(hit.xyz, n, d, base, 0), 1.0);
}
