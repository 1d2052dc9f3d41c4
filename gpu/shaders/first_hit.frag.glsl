// Pass 1 (paper Figure 2): the first hit of every primary ray, as per-pixel ray data for the
// passes after it. 32 bytes per pixel in two RGBA32F targets:
//   o_hit    = (hit point xyz, t)       t = -1 on a miss
//   o_normal = (unit normal xyz, steps) normal 0 on a miss; steps = sign-search steps
//              (interval: ranges popped, negative when the full-stack fallback ran;
//              analytic: candidate roots; + 0.5 when a model loop stopped at its cap)
// root_method.glsl is the method's root search (the pass chain maps it to root_approx.glsl,
// root_interval.glsl or root_analytic.glsl).
#include "common.glsl"
#include "root_method.glsl"
#include "normals.glsl"

layout(location = 0) out vec4 o_hit;
layout(location = 1) out vec4 o_normal;

bool firstHit(vec3 o, vec3 d, float t0, float t1, out float t, out float steps) {
  int n = 0;
#if defined(HF_METHOD_INTERVAL)
  bool stackFull = false;
  bool hit = intervalHit(o, d, t0, t1, false, t, n, stackFull);
  steps = stackFull ? -float(max(n, 1)) : float(n);
#elif defined(HF_METHOD_ANALYTIC)
  bool hit = analyticHit(o, d, t0, t1, false, t, n);
  steps = float(n);
#else
  bool hit = approxFirstHit(o, d, t0, t1, t, n);
  steps = float(n);
#endif
  return hit;
}

void main() {
  ivec2 px = pixelCoord();
  vec3 o = u_eye;
  vec3 d = primaryDirection(px);
  float t0, t1, t;
  float steps = 0.0;
  bool hit = clipToBox(o, d, t0, t1) && firstHit(o, d, t0, t1, t, steps);
  // + 0.5: the pixel's ray met a loop cap (approx: its search ended there, as on the CPU)
#if defined(HF_METHOD_INTERVAL) || defined(HF_METHOD_ANALYTIC)
  bool capped = hf_loop_cap_hit;
#else
  bool capped = hf_search_capped;
#endif
  if (capped) steps += steps < 0.0 ? -0.5 : 0.5;
  if (hit) {
    vec3 p = o + t * d;
    vec3 n = surfaceNormal(p);
    if (!(dot(n, n) > 0.5)) n = -d;  // no usable gradient (zero, NaN): face the ray, as the CPU
    o_hit = vec4(p, t);
    o_normal = vec4(n, steps);
  } else {
    o_hit = vec4(0.0, 0.0, 0.0, -1.0);
    o_normal = vec4(0.0, 0.0, 0.0, steps);
  }
}
