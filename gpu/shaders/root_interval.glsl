// The interval method on the GPU (paper 4.1.3; CPU twin: hfc/methods/interval_ray.h): the
// ray's t-range is bisected with an explicit stack (no recursion), nearest half first; a range
// whose enclosure hf_interval(box) excludes 0 is dropped, one entirely inside is the hit, and
// a range narrower than the tolerance is confirmed and refined on point values. A full stack
// falls back to a sign search over the range that could not be split (counted, never a
// silent miss). A ray that would examine more than its cap of ranges is a miss, reported as a
// full stack (docs/ray_methods.md, "Float overflow"); the cap is 4 u_maxSteps ranges, as
// hfc::intervalMaxPops. A range whose enclosure overflowed float (hf_ioverflow) is searched on
// point values as a full stack's, never split. Needs from the model code: hf_value, hf_interval.
#include "root_approx.glsl"
uniform int u_intervalStack;  // entries used, <= 64

// hf_ioverflow after the call: the enclosure's float arithmetic overflowed (interval.glsl).
vec2 encloseSegment(vec3 o, vec3 d, float a, float b) {
  vec3 pa = o + a * d, pb = o + b * d;
  hf_ioverflow = false;
  return hf_interval(min(pa, pb), max(pa, pb));
}

// docs/ray_methods.md, "Loop caps": a point value that stops at a loop cap ends the ray as a
// miss (hf_point_capped), as the CPU's twin does; a capped point is on neither side.
bool hf_point_capped = false;
bool insideAt(vec3 o, vec3 d, float t, float sgn) {
  bool capBefore = hf_loop_cap_hit;
  hf_loop_cap_hit = false;
  float f = hfValueAt(o + t * d);  // float, or double where float overflows (root_approx)
  hf_point_capped = hf_point_capped || hf_loop_cap_hit;
  hf_loop_cap_hit = capBefore || hf_loop_cap_hit;
  return !hf_point_capped && foundSide(f, sgn);
}

// steps: ranges examined; stackFull: the fallback search ran or the range cap was reached.
bool intervalHit(vec3 o, vec3 d, float t0, float t1, bool seekExit, out float t, out int steps,
                 out bool stackFull) {
  float sgn = seekExit ? -1.0 : 1.0;
  float sa[64], sb[64];
  int cap = clamp(u_intervalStack, 2, 64);
  int sp = 0;
  sa[0] = t0;
  sb[0] = t1;
  sp = 1;
  steps = 0;
  stackFull = false;
  t = -1.0;
  hf_point_capped = false;
  while (sp > 0) {
    if (steps >= 4 * max(u_maxSteps, 1)) {  // hfc::intervalMaxPops
      stackFull = true;
      return false;
    }
    --sp;
    float a = sa[sp], b = sb[sp];
    ++steps;
    vec2 e = encloseSegment(o, d, a, b);
    bool overflowed = hf_ioverflow;
    // docs/ray_methods.md: inside is f > 0; an empty enclosure (e.x > e.y: no point of the
    // range has a value) is all outside. none: no point on the sought side; all: every point.
    bool empty = e.x > e.y;
    bool none = seekExit ? !empty && e.x > 0.0 : empty || e.y <= 0.0;
    bool all = seekExit ? empty || e.y <= 0.0 : !empty && e.x > 0.0;
    if (none) continue;
    if (all) {
      t = a;
      return true;
    }
    if (b - a <= u_tol) {
      if (insideAt(o, d, a, sgn)) {
        t = a;
        return true;
      }
      if (hf_point_capped) return false;
      if (!insideAt(o, d, b, sgn)) {
        if (hf_point_capped) return false;
        continue;
      }
      for (int k = 0; k < 8; ++k) {
        float m = 0.5 * (a + b);
        if (insideAt(o, d, m, sgn)) b = m; else a = m;
        if (hf_point_capped) return false;
      }
      t = 0.5 * (a + b);
      return true;
    }
    // docs/ray_methods.md, "Float overflow": an overflowed enclosure that decides nothing is
    // searched on point values, as a full stack's range, never split (not counted)
    if (sp + 2 > cap || overflowed) {
      stackFull = stackFull || !overflowed;
      if (insideAt(o, d, a, sgn)) {
        t = a;
        return true;
      }
      if (hf_point_capped) return false;
      float prev = a;
      for (int k = 1; k <= u_maxSteps; ++k) {
        float tk = min(a + float(k) * u_step, b);
        if (insideAt(o, d, tk, sgn)) {
          float lo = prev, hi = tk;
          for (int it = 0; it < 40 && hi - lo > u_tol; ++it) {
            float m = 0.5 * (lo + hi);
            if (insideAt(o, d, m, sgn)) hi = m; else lo = m;
            if (hf_point_capped) return false;
          }
          t = 0.5 * (lo + hi);
          return true;
        }
        if (hf_point_capped) return false;
        prev = tk;
        if (tk >= b) break;
      }
      continue;
    }
    float m = 0.5 * (a + b);
    sa[sp] = m;
    sb[sp] = b;
    ++sp;
    sa[sp] = a;
    sb[sp] = m;
    ++sp;
  }
  return false;
}
