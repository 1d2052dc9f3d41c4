// The root search of the secondary-ray passes: any ray, any method (root_method.glsl is the
// chosen root_*.glsl, as in the first-hit pass), either direction. seekExit = true looks for the
// first t where f goes from inside (>= 0) to outside (< 0), for refracted rays inside the solid
// (docs/ray_methods.md 5: root_approx's approxHitDir swaps the sign roles; the interval and
// analytic searches take seekExit themselves). Rays are clipped to the box and to [tmin, tmax].
#include "common.glsl"
#include "root_method.glsl"

// docs/secondary_rays.md: eps = max(10 tol, 1e-3), the offset of every secondary origin.
uniform float u_eps;


// The first crossing along o + t d in [t0, t1] (already clipped). stackFull: the interval
// method's full-stack fallback ran.
bool searchRoot(vec3 o, vec3 d, float t0, float t1, bool seekExit, out float t, out bool stackFull) {
  int n = 0;
  stackFull = false;
#if defined(HF_METHOD_INTERVAL)
  return intervalHit(o, d, t0, t1, seekExit, t, n, stackFull);
#elif defined(HF_METHOD_ANALYTIC)
  return analyticHit(o, d, t0, t1, seekExit, t, n);
#else
  return approxHitDir(o, d, t0, t1, seekExit, t, n);
#endif
}

// A secondary ray: clipToBox, then [tmin, tmax] (std::max/std::min order as the CPU).
bool traceRay(vec3 o, vec3 d, float tmin, float tmax, bool seekExit, out float t, out bool stackFull) {
  float t0, t1;
  t = -1.0;
  stackFull = false;
  if (!clipToBox(o, d, t0, t1)) return false;
  t0 = (t0 < tmin) ? tmin : t0;
  t1 = (tmax < t1) ? tmax : t1;
  if (!(t0 <= t1)) return false;
  return searchRoot(o, d, t0, t1, seekExit, t, stackFull);
}
