// Secondary pass: refracted rays (docs/secondary_rays.md "Refraction"). Entering:
// t1 = refract(d, n_f, 1 / ior) from p - eps n_f, searching for the exit q (f from inside to
// outside) with outward normal n2; leaving: t2 = refract(t1, -n2, ior), on total internal
// reflection the environment in reflect(t1, -n2); else from q + eps n2 along t2 a hit gives the
// local shading, a miss the environment in t2. No exit inside the box: the environment in t1.
// (GLSL refract is the formula the CPU twin uses; a zero t1, possible only for ior < 1, is
// treated as total reflection at the entry: the environment in reflect(d, n_f).)
// Output (RGBA32F, 16 bytes per pixel):
//   o_refract = (refracted colour rgb, interval full-stack events)
#include "root_search.glsl"
#include "local_shade.glsl"
#include "environment.glsl"

uniform sampler2D u_hitTex;     // first_hit o_hit
uniform sampler2D u_normalTex;  // first_hit o_normal
uniform float u_ior;

layout(location = 0) out vec4 o_refract;

void main() {
  ivec2 g = ivec2(gl_FragCoord.xy);
  vec4 hit = texelFetch(u_hitTex, g, 0);
  if (hit.w < 0.0) {
    o_refract = vec4(0.0);
    return;
  }
  vec3 d = primaryDirection(pixelCoord());
  vec3 n = texelFetch(u_normalTex, g, 0).xyz;
  vec3 nf = facing(n, d);
  vec3 dir = refract(d, nf, 1.0 / u_ior);
  int full = 0;
  vec3 c;
  if (dot(dir, dir) == 0.0) {
    c = environmentColor(reflect(d, nf));
  } else {
    vec3 o = hit.xyz - u_eps * nf;
    c = environmentColor(dir);
    for (int k = 0; k < 2; ++k) {  // k = 0: the exit; k = 1: the ray that left
      float t;
      bool stackFull;
      bool h = traceRay(o, dir, 0.0, HF_INF, k == 0, t, stackFull);
      if (stackFull) ++full;
      if (!h) {
        c = environmentColor(dir);
        break;
      }
      vec3 q = o + t * dir;
      vec3 nq = hitNormal(q, k == 0 ? dir : -dir);
      if (k == 1) {
        c = shadeBlinnPhong(q, nq, dir, surfaceBase(q), 0);
        break;
      }
      vec3 t2 = refract(dir, -nq, u_ior);
      if (dot(t2, t2) == 0.0) {
        c = environmentColor(reflect(dir, -nq));
        break;
      }
      o = q + u_eps * nq;
      dir = t2;
    }
  }
  o_refract = vec4(c, float(full));
}
