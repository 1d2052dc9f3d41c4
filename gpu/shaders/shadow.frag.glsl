// Secondary pass: shadow rays (docs/secondary_rays.md "Shadows"). For each light, from
// p + eps n_f towards the light over [eps, |L - p|] (clipped to the box): blocked when the
// search finds an entry. A light behind the side the shading sees is not traced (it adds no
// light either way). Output (RGBA32F, 16 bytes per pixel):
//   o_shadow = (bit mask of blocked lights, interval full-stack events, 0, 0)
#include "root_search.glsl"
#include "shading.glsl"

uniform sampler2D u_hitTex;     // first_hit o_hit
uniform sampler2D u_normalTex;  // first_hit o_normal

layout(location = 0) out vec4 o_shadow;

void main() {
  ivec2 g = ivec2(gl_FragCoord.xy);
  vec4 hit = texelFetch(u_hitTex, g, 0);
  if (hit.w < 0.0) {
    o_shadow = vec4(0.0);
    return;
  }
  vec3 d = primaryDirection(pixelCoord());
  vec3 n = texelFetch(u_normalTex, g, 0).xyz;
  vec3 nf = dot(n, d) < 0.0 ? n : -n;
  vec3 ns = dot(n, d) > 0.0 ? -n : n;  // the normal shadeBlinnPhong uses
  vec3 p = hit.xyz;
  vec3 o = p + u_eps * nf;
  int mask = 0, full = 0;
  for (int i = 0; i < u_lightCount; ++i) {  // one call site of the search
    vec3 toLight = u_lightPos[i] - p;
    // a light behind the shaded side adds nothing (shadeBlinnPhong): no ray to trace
    if (!(dot(ns, safeNormalize(toLight)) > 0.0)) continue;
    float dist = sqrt(dot(toLight, toLight));
    float t;
    bool stackFull;
    if (traceRay(o, safeNormalize(toLight), u_eps, dist, false, t, stackFull)) mask |= 1 << i;
    if (stackFull) ++full;
  }
  o_shadow = vec4(float(mask), float(full), 0.0, 0.0);
}
