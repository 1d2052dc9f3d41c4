// Local shading at a secondary hit q seen along dir (docs/secondary_rays.md): Blinn-Phong with
// the model colour at q, no shadows and no further rays. Without a usable gradient (zero, NaN)
// the normal faces the ray, as in the first-hit pass.
#include "normals.glsl"
#include "shading.glsl"

vec3 surfaceBase(vec3 p) {
  vec3 base = u_matColor;
#if HF_S_DIM >= 3
  float s[HF_S_DIM];
  hf_attrs(p, s);
  base = clampColor(vec3(s[0], s[1], s[2]));
#endif
  return base;
}

// fallback: the normal used when the gradient gives none (-dir at an entry, dir at an exit).
vec3 hitNormal(vec3 q, vec3 fallback) {
  vec3 n = surfaceNormal(q);
  if (!(dot(n, n) > 0.5)) n = fallback;
  return n;
}

// n_f: the normal facing the incoming ray.
vec3 facing(vec3 n, vec3 d) { return dot(n, d) < 0.0 ? n : -n; }
