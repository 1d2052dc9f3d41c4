// The approximate method's pruned entry search (docs/ray_methods.md, "Tape pruning per cell",
// GPU): the plain search's samples t0 + k step and its first bracket, with the per-cell prune
// mask (a 3D texture of the sign grid, gpu/passes/mask_texture.h) read at each sample:
// * a sample in a cell proven outside (skip distance >= 1) is negative and is not evaluated
//   (the proof covers a thousandth of a cell beyond the cell, far more than the rounding of a
//   sample's cell); the search jumps over the samples that lie in the cube of proven-outside
//   cells the distance clears. Skipping is a real loop on any GL implementation
//   (a loop ends for a group of fragments when all of them leave it), so a group evaluates
//   the model only as often as its busiest fragment needs to.
// * with HF_GUARDED_VALUE the evaluated samples run hf_value_guarded, the model with the
//   cell's choice bits (a pruned node becomes its surviving operand; the sign is the full
//   model's).
// A bracket's far end is always an evaluated sample; its near end, when skipped or evaluated
// guarded, is evaluated again with the full model, so the refinement and the normal are the
// plain search's.
#define HF_PRUNE_MASK 1
#include "root_approx.glsl"

uniform usampler3D hf_maskTex;
uniform vec3 hf_maskLo;    // the grid's box corner
uniform vec3 hf_maskInv;   // 1 / cell size
uniform vec3 hf_maskCell;  // cell size
uniform ivec3 hf_maskDims;

// The cell of p, or x = -1 outside the grid (beyond a thousandth of a cell; NaN included).
ivec3 hfMaskCell(vec3 p) {
  vec3 u = (p - hf_maskLo) * hf_maskInv;
  vec3 n = vec3(hf_maskDims);
  if (!(all(greaterThanEqual(u, vec3(-1e-3))) && all(lessThanEqual(u, n + vec3(1e-3)))))
    return ivec3(-1);
  return clamp(ivec3(floor(u)), ivec3(0), hf_maskDims - ivec3(1));
}

// The t at which o + t d leaves the box [lo, hi] (it starts inside); HF_INF when it never does.
float hfBoxExit(vec3 o, vec3 d, vec3 lo, vec3 hi) {
  float e = HF_INF;
  for (int a = 0; a < 3; ++a) {
    if (d[a] > 0.0) e = min(e, (hi[a] - o[a]) / d[a]);
    if (d[a] < 0.0) e = min(e, (lo[a] - o[a]) / d[a]);
  }
  return e;
}

bool prunedFirstHit(vec3 o, vec3 d, float t0, float t1, out float t, out int steps) {
  float ta = t0, fa = 0.0, tb = t0, fb = 0.0;
  bool found = false, ended = false;
  bool redo = false;      // evaluating the bracket's near end again with the full model
  bool nearFull = false;  // fa is the full model's value at ta
  bool capBefore = hf_loop_cap_hit;
  hf_loop_cap_hit = false;
  int k = 0;
  uvec4 w = uvec4(0u);
#if defined(HF_SPAN_CULL)
  int cullLen = HF_SPAN_CULL_FIRST, plainUntil = 0, last = hfLastSample(t0, t1);
#endif
  for (;;) {
    // Skip the samples of proven-outside cells.
    for (;;) {
      w = uvec4(0u);
      if (redo) break;
      float tk = hfSample(k, t0, t1);
      ivec3 c = hfMaskCell(o + tk * d);
      if (c.x < 0) break;
      w = texelFetch(hf_maskTex, c, 0);
      if (w.x < 1u) break;
      if (k > 0 && (tk == t1 || k >= u_maxSteps)) {
        ended = true;
        break;
      }
      // Every sample before the ray leaves the cube of radius w.x - 1 around c lies in a cell
      // proven outside: jump to one sample short of that exit (or the next sample).
      int r = int(w.x) - 1;
      vec3 lo = hf_maskLo + vec3(c - ivec3(r)) * hf_maskCell;
      vec3 hi = hf_maskLo + vec3(c + ivec3(r + 1)) * hf_maskCell;
      float e = min(hfBoxExit(o, d, lo, hi), t1);
      float q = (e - t0) / u_step - 1.0;
      int kj = q > float(k + 1) ? (q < float(u_maxSteps) ? int(q) : u_maxSteps) : k + 1;
      k = kj;
      ta = hfSample(k - 1, t0, t1);  // the near end of a bracket that ends at sample k
      nearFull = false;
    }
    if (ended) break;
#if defined(HF_SPAN_CULL)
    // docs/ray_methods.md, "Span culling": a proven run of samples is jumped like the
    // proven cells (its last sample is evaluated, with that sample's cell mask)
    if (!redo) {
      int kc = hfCullFrom(o, d, t0, t1, k, last, 1.0, cullLen, plainUntil);
      if (kc != k) {
        k = kc;
        ta = hfSample(k - 1, t0, t1);
        nearFull = false;
        ivec3 c = hfMaskCell(o + hfSample(k, t0, t1) * d);
        w = c.x < 0 ? uvec4(0u) : texelFetch(hf_maskTex, c, 0);
      }
    }
#endif
    float tq = redo ? ta : hfSample(k, t0, t1);
#if defined(HF_GUARDED_VALUE)
    float fq = hf_value_guarded(o + tq * d, w.yzw);
#if defined(HF_DOUBLE_VALUE)
    // docs/ray_methods.md, "Float overflow": no finite guarded value, so the full model's, in
    // double where float has none either
    if (isnan(fq) || isinf(fq)) fq = hfAlong(o, d, tq);
#endif
#else
    float fq = hfAlong(o, d, tq);
#endif
    if (redo) {
      fa = fq;
      break;
    }
    if (hf_loop_cap_hit) break;
    if (foundSide(fq, 1.0)) {
      tb = tq;
      fb = fq;
      found = true;
#if defined(HF_GUARDED_VALUE)
      // the refinement starts from the full model's values at both ends
      if (w.y != 0u || w.z != 0u || w.w != 0u) fb = hfAlong(o, d, tb);
#endif
      if (k > 0 && !nearFull) {
        redo = true;
        continue;
      }
      break;
    }
    if (k > 0 && (tq == t1 || k >= u_maxSteps)) break;
    ta = tq;
    fa = fq;
#if defined(HF_GUARDED_VALUE)
    nearFull = w.y == 0u && w.z == 0u && w.w == 0u;
#else
    nearFull = true;
#endif
    ++k;
  }
  t = -1.0;
  if (hf_loop_cap_hit) {
    hf_search_capped = true;
    steps = max(k, 1);
    return false;
  }
  hf_loop_cap_hit = capBefore;
  if (found && k == 0) {
    t = t0;
    steps = 1;
    return true;
  }
  steps = k;
  if (!found) return false;
  t = refineRootDir(o, d, ta, fa, tb, fb, 1.0);
  return true;
}
