// Secondary pass: refracted rays (docs/secondary_rays.md "Refraction"), up to
// u_refractionDepth passes through the solid. A pass enters at p: t1 = refract(d, n_f, 1 / ior)
// from p - eps n_f, searching for the exit q (f from inside to outside) with outward normal n2;
// leaving: t2 = refract(t1, -n2, ior), on total internal reflection the environment in
// reflect(t1, -n2); else from q + eps n2 along t2 a miss adds w * environment(t2), and a hit q'
// adds w * local(q') on the last pass, else w (1 - transparency) local(q') while the next pass
// enters at q' with w *= transparency. No exit inside the box: the environment in t1.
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
uniform int u_refractionDepth;
uniform float u_transparency;

layout(location = 0) out vec4 o_refract;

// Entering at p (incoming d, normal n): the refracted direction and origin; false (with the
// direction of the total reflection in r) when there is none.
bool enter(vec3 p, vec3 n, vec3 d, out vec3 o, out vec3 dir, out vec3 r) {
  vec3 nf = facing(n, d);
  dir = refract(d, nf, 1.0 / u_ior);
  o = p - u_eps * nf;
  r = reflect(d, nf);
  return dot(dir, dir) != 0.0;
}

void main() {
  ivec2 g = ivec2(gl_FragCoord.xy);
  vec4 hit = texelFetch(u_hitTex, g, 0);
  if (hit.w < 0.0) {
    o_refract = vec4(0.0);
    return;
  }
  vec3 d = primaryDirection(pixelCoord());
  vec3 n = texelFetch(u_normalTex, g, 0).xyz;
  vec3 c = vec3(0.0), o, dir, r;
  float w = 1.0;
  int full = 0;
  if (!enter(hit.xyz, n, d, o, dir, r)) {
    o_refract = vec4(environmentColor(r), 0.0);
    return;
  }
  // k even: the exit search inside the solid; k odd: the ray that left it.
  for (int k = 0; k < 2 * u_refractionDepth; ++k) {  // one call site of the search
    bool inside = (k % 2) == 0;
    float t;
    bool stackFull;
    bool h = traceRay(o, dir, 0.0, HF_INF, inside, t, stackFull);
    if (stackFull) ++full;
    if (!h) {
      c += w * environmentColor(dir);
      break;
    }
    vec3 q = o + t * dir;
    vec3 nq = hitNormal(q, inside ? dir : -dir);
    if (inside) {
      vec3 t2 = refract(dir, -nq, u_ior);
      if (dot(t2, t2) == 0.0) {
        c += w * environmentColor(reflect(dir, -nq));
        break;
      }
      o = q + u_eps * nq;
      dir = t2;
      continue;
    }
    vec3 lq = shadeBlinnPhong(q, nq, dir, surfaceBase(q), 0);
    if (k + 1 >= 2 * u_refractionDepth) {
      c += w * lq;
      break;
    }
    c += w * (1.0 - u_transparency) * lq;
    w *= u_transparency;
    if (!enter(q, nq, dir, o, dir, r)) {
      c += w * environmentColor(r);
      break;
    }
  }
  o_refract = vec4(c, float(full));
}
