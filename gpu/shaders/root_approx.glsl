// The approximate method (paper 4.1.1, docs/ray_methods.md): uniform sign search from the box
// entry, then safeguarded Newton on the bracket (regula falsi / bisection when Newton leaves it).
// Written for any ray (o, d, [t0, t1]) so secondary-ray passes reuse it.
uniform float u_step;      // sign-search step (world units along the ray)
uniform float u_tol;       // root tolerance in t
uniform int u_maxSteps;    // cap on sign-search steps
bool hf_search_capped = false;  // a search of this invocation ended at a loop cap

// docs/ray_methods.md, "Float overflow": a sample whose float value is not finite is
// evaluated again in double with the full model (hf_value_d, emitted only for models that can
// leave float's range: HF_DOUBLE_VALUE), and the double value's sign decides, carried as
// +-HF_FLT_MAX (a double NaN stays NaN: no value). The CPU's twin: hfc::DoubleResampler.
const float HF_FLT_MAX = 3.40282347e38;
float hfValueAt(vec3 p) {
  float f = hf_value(p);
#if defined(HF_DOUBLE_VALUE)
  if ((isnan(f) || isinf(f)) && !hf_last_capped()) {
    double g = hf_value_d(dvec3(p));
    f = g > 0.0LF ? HF_FLT_MAX : (g <= 0.0LF ? -HF_FLT_MAX : hf_nan());
  }
#endif
  return f;
}
float hfAlong(vec3 o, vec3 d, float t) { return hfValueAt(o + t * d); }

// Sample k of a search over [t0, t1]: t0, then t0 + k step clamped to t1.
float hfSample(int k, float t0, float t1) { return k == 0 ? t0 : min(t0 + float(k) * u_step, t1); }

#if defined(HF_SPAN_CULL)
// docs/ray_methods.md, "Span culling" (CPU twin: hfc::cullRanges, the same rule): a run of
// samples whose segment the model's enclosure puts wholly on the searched side, with the sign
// grid's margin, is not evaluated; the run's last sample is, as a bracket's near end. Runs
// start at HF_SPAN_CULL_FIRST samples; a proven run doubles the next (up to
// HF_SPAN_CULL_LONGEST), an unproven one is halved down to the first length, past which that
// many samples are evaluated. The constants are hfc's (span_cull.h, kSignMargin), defined
// with HF_SPAN_CULL by gpu::emitForMethod.
bool hfSegmentProven(vec3 o, vec3 d, float ta, float tb, float sgn) {
  vec3 pa = o + ta * d, pb = o + tb * d;
  vec3 pad = HF_SPAN_CULL_PAD * (abs(o) + max(abs(ta), abs(tb)) * abs(d));
  hf_ioverflow = false;
  vec2 e = hf_interval(min(pa, pb) - pad, max(pa, pb) + pad);
  if (hf_ioverflow || !(e.x <= e.y)) return false;  // overflowed, empty or NaN: no proof
  float mag = max(isinf(e.x) ? 0.0 : abs(e.x), isinf(e.y) ? 0.0 : abs(e.y));
  float m = HF_SPAN_CULL_MARGIN * (1.0 + mag);
  return sgn > 0.0 ? e.y < -m : e.x > m;
}

// The last sample index of a search over [t0, t1]: hfc::lastSampleIndex.
int hfLastSample(float t0, float t1) {
  float q = (t1 - t0) / u_step;
  int k = !(q < float(u_maxSteps)) ? u_maxSteps + 1 : (q < 1.0 ? 1 : int(q + 1.0));
  while (k > 1 && t0 + float(k - 1) * u_step >= t1) --k;
  while (k <= u_maxSteps && t0 + float(k) * u_step < t1) ++k;
  return min(k, u_maxSteps);
}

// The next sample to evaluate from k: the last sample of the run from k that is proven, or k
// itself (then the samples up to plainUntil are evaluated without trying).
int hfCullFrom(vec3 o, vec3 d, float t0, float t1, int k, int last, float sgn, inout int len,
               inout int plainUntil) {
  if (k < plainUntil) return k;
  for (int run = len; run >= HF_SPAN_CULL_FIRST; run /= 2) {
    int ke = min(k + run - 1, last);
    if (ke <= k) break;
    if (hfSegmentProven(o, d, hfSample(k, t0, t1), hfSample(ke, t0, t1), sgn)) {
      len = min(2 * run, HF_SPAN_CULL_LONGEST);
      return ke;
    }
  }
  len = HF_SPAN_CULL_FIRST;
  plainUntil = k + HF_SPAN_CULL_FIRST;
  return k;
}
#endif

// Whether f ends the search (docs/ray_methods.md, "What counts as a surface"): inside is
// f > 0, so an entry needs f > 0 and an exit f <= 0 or no value (NaN).
bool foundSide(float f, float sgn) { return sgn > 0.0 ? f > 0.0 : !(f > 0.0); }

// Root in the bracket [a, b] with !foundSide(f(a)), foundSide(f(b)) (sgn = -1: the exit of a ray
// inside the solid). Newton's candidate and the regula falsi point do not depend on sgn.
float refineRootDir(vec3 o, vec3 d, float a, float fa, float b, float fb, float sgn) {
  float ratio = (b - a) / u_tol;
  int n = ratio > 1.0 ? clamp(int(ceil(log2(ratio))), 1, HF_NEWTON_MAX_ITERATIONS) : 1;
  float t = a;  // Newton from the near end finds the first root of a multi-root bracket
#if defined(HF_DOUBLE_VALUE)
  // an end with no finite float value (its sign came from double): bisection on the samples'
  // signs to the tolerance, as the CPU (float values and gradients there are inf or NaN); the
  // hit is the found end, where the normal is taken on the sought side of the surface
  if (!(abs(fa) < HF_FLT_MAX) || !(abs(fb) < HF_FLT_MAX)) {
    for (int i = 0; i < n; ++i) {
      float c = 0.5 * (a + b);
      if (foundSide(hfAlong(o, d, c), sgn)) b = c; else a = c;
      if (b - a < u_tol) break;
    }
    return b;
  }
#endif
  for (int i = 0; i < n; ++i) {
    vec4 g = hf_gradient(o + t * d);
    float gp = dot(g.xyz, d);
    float c = (gp != 0.0) ? t - g.w / gp : a;
    // a Newton step below tol/16 (HF_NEWTON_CONVERGED) has converged: take it and stop (the
    // bracket test would otherwise reject it at an end point and bisect away from the root)
    bool converged = gp != 0.0 && abs(g.w / gp) < u_tol * HF_NEWTON_CONVERGED && c >= a && c <= b;
    if (!converged && (gp == 0.0 || !(c > a && c < b))) {
      float den = fb - fa;
      c = (den != 0.0) ? a - fa * (b - a) / den : 0.5 * (a + b);
      if (!(c > a && c < b)) c = 0.5 * (a + b);
    }
    float fc = hfAlong(o, d, c);
    if (foundSide(fc, sgn)) {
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

// First crossing along o + t d in [t0, t1]: entry (f from <= 0 to > 0), or with seekExit the
// exit (sign roles swapped). steps: sign-search steps. k = 0 is the range start itself
// (already on the far side: hit at t0, steps = 1). One call site of hf_value for the whole
// search: Mesa inlines every call, and big models compile slowly.
bool approxHitDir(vec3 o, vec3 d, float t0, float t1, bool seekExit, out float t, out int steps) {
  float sgn = seekExit ? -1.0 : 1.0;
  float ta = t0, fa = 0.0, tb = t0, fb = 0.0;
  bool found = false;
  // docs/ray_methods.md, "Loop caps": a sample whose evaluation stops at a loop cap ends the
  // ray as a miss (hf_search_capped), so a runaway loop costs one capped evaluation per ray.
  bool capBefore = hf_loop_cap_hit;
  hf_loop_cap_hit = false;
  int k = 0;
#if defined(HF_SPAN_CULL)
  int cullLen = HF_SPAN_CULL_FIRST, plainUntil = 0, last = hfLastSample(t0, t1);
#endif
  for (;; ++k) {
#if defined(HF_SPAN_CULL)
    k = hfCullFrom(o, d, t0, t1, k, last, sgn, cullLen, plainUntil);
#endif
    float tk = hfSample(k, t0, t1);
    float fk = hfAlong(o, d, tk);
    if (hf_loop_cap_hit) break;
    if (foundSide(fk, sgn)) {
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
  if (hf_loop_cap_hit) {
    hf_search_capped = true;
    steps = max(k, 1);
    return false;
  }
  hf_loop_cap_hit = capBefore;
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

#if defined(HF_PRUNE_MASK)
// root_approx_guarded.glsl: the search with the prune mask
bool prunedFirstHit(vec3 o, vec3 d, float t0, float t1, out float t, out int steps);
#endif

bool approxFirstHit(vec3 o, vec3 d, float t0, float t1, out float t, out int steps) {
#if defined(HF_PRUNE_MASK)
  return prunedFirstHit(o, d, t0, t1, t, steps);
#else
  return approxHitDir(o, d, t0, t1, false, t, steps);
#endif
}
