// Secondary pass: reflected rays (docs/secondary_rays.md "Reflection"), up to u_reflectionDepth
// bounces. Bounce k from p along r = d - 2 dot(d, n_f) n_f, origin p + eps n_f: a miss adds
// w * environment(r) and ends; a hit q adds w * local(q) on the last bounce (or when the
// material does not reflect), else w (1 - reflectivity) local(q), and the chain continues from q
// with w *= reflectivity. Output (RGBA32F, 16 bytes per pixel):
//   o_reflect = (reflected colour rgb, interval full-stack events)
#include "root_search.glsl"
#include "local_shade.glsl"
#include "environment.glsl"

uniform sampler2D u_hitTex;     // first_hit o_hit
uniform sampler2D u_normalTex;  // first_hit o_normal
uniform int u_reflectionDepth;
uniform float u_reflectivity;

layout(location = 0) out vec4 o_reflect;

void main() {
  ivec2 g = ivec2(gl_FragCoord.xy);
  vec4 hit = texelFetch(u_hitTex, g, 0);
  if (hit.w < 0.0) {
    o_reflect = vec4(0.0);
    return;
  }
  vec3 d = primaryDirection(pixelCoord());
  vec3 n = texelFetch(u_normalTex, g, 0).xyz;
  vec3 p = hit.xyz;
  vec3 c = vec3(0.0);
  float w = 1.0;
  int full = 0;
  for (int k = 0; k < u_reflectionDepth; ++k) {  // one call site of the search and the shading
    vec3 nf = facing(n, d);
    vec3 r = d - 2.0 * dot(d, nf) * nf;
    vec3 o = p + u_eps * nf;
    float t;
    bool stackFull;
    bool h = traceRay(o, r, 0.0, HF_INF, false, t, stackFull);
    if (stackFull) ++full;
    if (!h) {
      c += w * environmentColor(r);
      break;
    }
    vec3 q = o + t * r;
    vec3 nq = hitNormal(q, -r);
    vec3 lq = shadeBlinnPhong(q, nq, r, surfaceBase(q), 0);
    if (k + 1 >= u_reflectionDepth || !(u_reflectivity > 0.0)) {
      c += w * lq;
      break;
    }
    c += w * (1.0 - u_reflectivity) * lq;
    w *= u_reflectivity;
    p = q;
    n = nq;
    d = r;
  }
  o_reflect = vec4(c, float(full));
}
