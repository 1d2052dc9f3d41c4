// The root search of the secondary-ray passes: any ray, any method (root_method.glsl is the
// chosen root_*.glsl, as in the first-hit pass), either direction. seekExit = true looks for the
// first t where f goes from inside (>= 0) to outside (< 0), for refracted rays inside the solid
// (docs/ray_methods.md 5: the approximate search with the sign roles swapped; the interval and
// analytic searches take seekExit themselves). Rays are clipped to the box and to [tmin, tmax].
#include "common.glsl"
#include "root_method.glsl"

// docs/secondary_rays.md: eps = max(10 tol, 1e-3), the offset of every secondary origin.
uniform float u_eps;

#if !defined(HF_METHOD_INTERVAL) && !defined(HF_METHOD_ANALYTIC)
// root_approx's refineRoot (keep the two identical) on sgn * f: the bracket is [a, b] with sgn f(a) < 0 <= sgn f(b).
// Newton's candidate and the regula falsi point do not change with the sign of f.
float refineRootDir(vec3 o, vec3 d, float a, float fa, float b, float fb, float sgn) {
  float ratio = (b - a) / u_tol;
  int n = ratio > 1.0 ? clamp(int(ceil(log2(ratio))), 1, 50) : 1;
  float t = a;  // Newton from the near end (docs/ray_methods.md 3)
  for (int i = 0; i < n; ++i) {
    vec4 g = hf_gradient(o + t * d);
    float gp = dot(g.xyz, d);
    float c = (gp != 0.0) ? t - g.w / gp : a;
    bool converged = gp != 0.0 && abs(g.w / gp) < u_tol * (1.0 / 16.0) && c >= a && c <= b;
    if (!converged && (gp == 0.0 || !(c > a && c < b))) {
      float den = fb - fa;
      c = (den != 0.0) ? a - fa * (b - a) / den : 0.5 * (a + b);
      if (!(c > a && c < b)) c = 0.5 * (a + b);
    }
    float fc = hfAlong(o, d, c);
    if (sgn * fc >= 0.0) {
      b = c;
      fb = fc;
    } else {
      a = c;
      fa = fc;
    }
    t = c;
    if (converged || b - a < u_tol) break;
  }
  return t;
}

// approxFirstHit with the sign roles swapped when seekExit (one hf_value call site).
bool approxHitDir(vec3 o, vec3 d, float t0, float t1, bool seekExit, out float t, out int steps) {
  float sgn = seekExit ? -1.0 : 1.0;
  float ta = t0, fa = 0.0, tb = t0, fb = 0.0;
  bool found = false;
  int k = 0;
  for (;; ++k) {
    float tk = k == 0 ? t0 : min(t0 + float(k) * u_step, t1);
    float fk = hfAlong(o, d, tk);
    if (sgn * fk >= 0.0) {
      tb = tk;
      fb = fk;
      found = true;
      break;
    }
    if (k > 0 && (tk == t1 || k >= u_maxSteps)) break;
    ta = tk;
    fa = fk;
  }
  t = -1.0;
  if (k == 0) {
    t = t0;
    steps = 1;
    return true;
  }
  steps = k;
  if (!found) return false;
  t = refineRootDir(o, d, ta, fa, tb, fb, sgn);
  return true;
}
#endif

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
