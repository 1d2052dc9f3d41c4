// Pass 1 (paper Figure 2): the first hit of every primary ray, as per-pixel ray data for the
// passes after it. 32 bytes per pixel in two RGBA32F targets:
//   o_hit    = (hit point xyz, t)       t = -1 on a miss
//   o_normal = (unit normal xyz, steps) normal 0 on a miss; steps = sign-search steps
#include "common.glsl"
#include "root_approx.glsl"
#include "normals.glsl"

layout(location = 0) out vec4 o_hit;
layout(location = 1) out vec4 o_normal;

void main() {
  ivec2 px = pixelCoord();
  vec3 o = u_eye;
  vec3 d = primaryDirection(px);
  float t0, t1, t;
  int steps = 0;
  if (clipToBox(o, d, t0, t1) && approxFirstHit(o, d, t0, t1, t, steps)) {
    vec3 p = o + t * d;
    o_hit = vec4(p, t);
    o_normal = vec4(surfaceNormal(p), float(steps));
  } else {
    o_hit = vec4(0.0, 0.0, 0.0, -1.0);
    o_normal = vec4(0.0, 0.0, 0.0, float(steps));
  }
}
