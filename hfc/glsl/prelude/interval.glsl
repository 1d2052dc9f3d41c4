// hfc GLSL prelude, interval form: sound enclosures vec2(lo, hi) for every op. Results are
// widened for float rounding; magnitudes beyond HF_BIG count as unbounded (and NaN as the
// whole line), so no inf or NaN ever travels.
#define HF_BIG 1e30
#define HF_PI 3.14159265
#define HF_TWO_PI 6.28318531
#define HF_HALF_PI 1.57079633
// Set when an op's whole box lies outside its domain (sqrt or log of a box of negatives): no
// point of the box has a value there. hf_interval returns the empty enclosure (lo > hi) for a
// model without branches, as the CPU's interval evaluator; with branches the flag is ignored
// and the op's enclosure is the whole line (sound, since no value needs enclosing).
bool hf_iempty = false;
// No value on the whole box (a coordinate past x[3], mod by 0, an index wholly out of range).
vec2 hf_inoval() {
  hf_iempty = true;
  return vec2(-HF_BIG, HF_BIG);
}
vec2 hf_iwiden(vec2 r, float rel, float absw) {
  float lo = r.x - abs(r.x) * rel - absw;
  float hi = r.y + abs(r.y) * rel + absw;
  if (isnan(lo)) lo = -HF_BIG;
  if (isnan(hi)) hi = HF_BIG;
  return vec2(clamp(lo, -HF_BIG, HF_BIG), clamp(hi, -HF_BIG, HF_BIG));
}
// exact arithmetic rounds to nearest: a few ulps suffice
vec2 hf_iw(vec2 r) { return hf_iwiden(r, 4.8e-7, 1e-30); }
// GPU transcendental functions are less accurate
vec2 hf_iwt(vec2 r) { return hf_iwiden(r, 1e-5, 2e-6); }
vec2 hf_ihull(vec2 a, vec2 b) { return vec2(min(a.x, b.x), max(a.y, b.y)); }
// Overflow (docs/ray_methods.md, "Float overflow"): set when an arithmetic op's enclosure left
// the form's range +-HF_BIG (or was NaN: 9e40 in float, inf - inf) from operands within it.
// The interval method then searches the range on point values instead of splitting it; the
// CPU's twin flags double's range (iv::takeOverflow).
bool hf_ioverflow = false;
bool hf_ibounded(vec2 a) { return abs(a.x) < HF_BIG && abs(a.y) < HF_BIG; }
vec2 hf_iov(vec2 r, vec2 a, vec2 b) {
  if (hf_ibounded(a) && hf_ibounded(b) && !hf_ibounded(r)) hf_ioverflow = true;
  return r;
}
// 1 = true on the whole box, 0 = false on the whole box, 2 = undecided
int hf_itruth(vec2 v) {
  if (v.x >= HF_EPS || v.y <= -HF_EPS) return 1;
  if (v.x > -HF_EPS && v.y < HF_EPS) return 0;
  return 2;
}
vec2 hf_ibool(int t) { return t == 1 ? vec2(1.0) : (t == 0 ? vec2(0.0) : vec2(0.0, 1.0)); }
vec2 hf_ineg(vec2 a) { return vec2(-a.y, -a.x); }
vec2 hf_iadd(vec2 a, vec2 b) { return hf_iov(hf_iw(a + b), a, b); }
vec2 hf_isub(vec2 a, vec2 b) { return hf_iov(hf_iw(vec2(a.x - b.y, a.y - b.x)), a, b); }
vec2 hf_imul(vec2 a, vec2 b) {
  vec4 p = vec4(a.x * b.x, a.x * b.y, a.y * b.x, a.y * b.y);
  vec2 r = vec2(min(min(p.x, p.y), min(p.z, p.w)), max(max(p.x, p.y), max(p.z, p.w)));
  return hf_iov(hf_iw(r), a, b);
}
vec2 hf_idiv(vec2 a, vec2 b) {
  if (b.x <= 0.0 && b.y >= 0.0) return vec2(-HF_BIG, HF_BIG);
  vec4 q = vec4(a.x / b.x, a.x / b.y, a.y / b.x, a.y / b.y);
  vec2 r = vec2(min(min(q.x, q.y), min(q.z, q.w)), max(max(q.x, q.y), max(q.z, q.w)));
  return hf_iov(hf_iw(r), a, b);
}
vec2 hf_iabs(vec2 a) {
  if (a.x >= 0.0) return a;
  if (a.y <= 0.0) return vec2(-a.y, -a.x);
  return vec2(0.0, max(-a.x, a.y));
}
vec2 hf_isquare(vec2 a) {
  vec2 m = hf_iabs(a);
  return hf_iov(hf_iw(m * m), a, a);
}
vec2 hf_isqrt(vec2 a) {
  if (a.y < 0.0) {
    hf_iempty = true;
    return vec2(-HF_BIG, HF_BIG);
  }
  return hf_iw(sqrt(max(a, vec2(0.0))));
}
vec2 hf_iexp(vec2 a) { return hf_iov(hf_iwt(exp(a)), a, a); }
vec2 hf_ilog(vec2 a) {
  if (a.y <= 0.0) hf_iempty = true;
  float lo = a.x > 0.0 ? log(a.x) : -HF_BIG;
  float hi = a.y > 0.0 ? log(a.y) : -HF_BIG;
  return hf_iwt(vec2(lo, hi));
}
vec2 hf_ilog10(vec2 a) {
  vec2 l = hf_ilog(a);
  return hf_iw(l * 0.434294482);
}
// does [lo, hi] contain c + 2 k pi for some integer k?
bool hf_ihas(vec2 a, float c) { return c + HF_TWO_PI * ceil((a.x - c) / HF_TWO_PI) <= a.y; }
vec2 hf_isin(vec2 a) {
  if (a.y - a.x >= HF_TWO_PI) return vec2(-1.0, 1.0);
  float s0 = sin(a.x), s1 = sin(a.y);
  vec2 r = vec2(min(s0, s1), max(s0, s1));
  if (hf_ihas(a, HF_HALF_PI)) r.y = 1.0;
  if (hf_ihas(a, -HF_HALF_PI)) r.x = -1.0;
  return clamp(hf_iwiden(r, 1e-5, 1e-5 + 1e-6 * max(abs(a.x), abs(a.y))), -1.0, 1.0);
}
vec2 hf_icos(vec2 a) {
  if (a.y - a.x >= HF_TWO_PI) return vec2(-1.0, 1.0);
  float c0 = cos(a.x), c1 = cos(a.y);
  vec2 r = vec2(min(c0, c1), max(c0, c1));
  if (hf_ihas(a, 0.0)) r.y = 1.0;
  if (hf_ihas(a, HF_PI)) r.x = -1.0;
  return clamp(hf_iwiden(r, 1e-5, 1e-5 + 1e-6 * max(abs(a.x), abs(a.y))), -1.0, 1.0);
}
vec2 hf_itan(vec2 a) {
  if (a.y - a.x >= HF_PI) return vec2(-HF_BIG, HF_BIG);
  float k = ceil((a.x - HF_HALF_PI) / HF_PI);
  // a pole inside (or at the rounding edge of) the box
  if (HF_HALF_PI + HF_PI * k <= a.y + 1e-5) return vec2(-HF_BIG, HF_BIG);
  return hf_iwt(vec2(tan(a.x), tan(a.y)));
}
vec2 hf_iasin(vec2 a) { return hf_iwt(asin(clamp(a, -1.0, 1.0))); }
vec2 hf_iacos(vec2 a) { vec2 c = acos(clamp(a, -1.0, 1.0)); return hf_iwt(vec2(c.y, c.x)); }
vec2 hf_iatan(vec2 a) { return hf_iwt(atan(a)); }
vec2 hf_iatan2(vec2 y, vec2 x) {
  // the box touches the origin or crosses the branch cut (negative x axis): whole range
  if (x.x <= 0.0 && y.x <= 0.0 && y.y >= 0.0) return vec2(-HF_PI - 1e-5, HF_PI + 1e-5);
  vec4 c = vec4(hf_atan2(y.x, x.x), hf_atan2(y.x, x.y), hf_atan2(y.y, x.x), hf_atan2(y.y, x.y));
  return hf_iwt(vec2(min(min(c.x, c.y), min(c.z, c.w)), max(max(c.x, c.y), max(c.z, c.w))));
}
vec2 hf_isinh(vec2 a) { return hf_iov(hf_iwt(sinh(a)), a, a); }
vec2 hf_icosh(vec2 a) {
  float c0 = cosh(a.x), c1 = cosh(a.y);
  float lo = (a.x <= 0.0 && a.y >= 0.0) ? 1.0 : min(c0, c1);
  return hf_iov(hf_iwt(vec2(lo, max(c0, c1))), a, a);
}
vec2 hf_itanh(vec2 a) { return clamp(hf_iwt(vec2(hf_tanh(a.x), hf_tanh(a.y))), -1.0, 1.0); }
vec2 hf_imin(vec2 a, vec2 b) { return min(a, b); }
vec2 hf_imax(vec2 a, vec2 b) { return max(a, b); }
vec2 hf_ifloor(vec2 a) { return floor(a); }
vec2 hf_iceil(vec2 a) { return ceil(a); }
vec2 hf_itrunc(vec2 a) { return trunc(a); }
vec2 hf_iround(vec2 a) { return floor(a + 0.5); }
vec2 hf_ifrac(vec2 a) {
  float t = trunc(a.x);
  if (t == trunc(a.y)) return hf_iw(a - t);
  return vec2(a.x < 0.0 ? -1.0 : 0.0, a.y > 0.0 ? 1.0 : 0.0);
}
vec2 hf_ifmod(vec2 a, vec2 b) {
  if (b.x == 0.0 && b.y == 0.0) return hf_inoval();
  if (b.x == b.y && b.x != 0.0) {
    float k = trunc(a.x / b.x);
    if (k == trunc(a.y / b.x)) return hf_iw(vec2(a.x - b.x * k, a.y - b.x * k));
  }
  float m = min(max(abs(b.x), abs(b.y)), max(abs(a.x), abs(a.y)));
  return vec2(a.x < 0.0 ? -m : 0.0, a.y > 0.0 ? m : 0.0);
}
// HyperFun '^' (value.glsl's hf_pow) over a box. A point exponent: the endpoints' powers
// (integer powers are monotone on each side of 0, real ones on a >= 0), with 0 where the box
// reaches |a| < EPS and the whole line at a pole; an interval exponent: a > 0 only, where
// exp(b log a) is monotone in each argument (corners). Few branches: Mesa compiles them slowly.
vec2 hf_ipow(vec2 a, vec2 b) {
  if (b.x != b.y) {
    if (a.x < HF_EPS) return vec2(-HF_BIG, HF_BIG);
    vec2 l = log(a);
    vec4 c = exp(vec4(b.x * l.x, b.x * l.y, b.y * l.x, b.y * l.y));
    return hf_iwt(vec2(min(min(c.x, c.y), min(c.z, c.w)), max(max(c.x, c.y), max(c.z, c.w))));
  }
  float e = b.x;
  bool integral = e - floor(e) < HF_EPS;
  vec2 aa = integral ? a : max(a, vec2(0.0));
  float p0 = hf_pow(aa.x, e), p1 = hf_pow(aa.y, e);
  vec2 r = vec2(min(p0, p1), max(p0, p1));
  bool reaches0 = aa.x < HF_EPS && aa.y > -HF_EPS;
  r = (reaches0 && e > HF_EPS) ? hf_ihull(r, vec2(0.0)) : r;
  r = (reaches0 && e < 0.0) ? vec2(-HF_BIG, HF_BIG) : r;
  return hf_iwiden(r, 1e-5 + 1.2e-7 * min(abs(e), 1e6), 1e-30);
}
// R-functions: ror and rand increase in both arguments, rsub increases in a, decreases in b.
// Their float error scales with the operands, not the result (a + sqrt(a^2 + b^2) cancels).
vec2 hf_irw(vec2 r, vec2 a, vec2 b) {
  float m = max(abs(a.x), abs(a.y)) + max(abs(b.x), abs(b.y));
  return hf_iov(hf_iwiden(r, 4.8e-7, 1e-30 + 6e-7 * m), a, b);
}
vec2 hf_iror(vec2 a, vec2 b) { return hf_irw(vec2(hf_ror(a.x, b.x), hf_ror(a.y, b.y)), a, b); }
vec2 hf_irand(vec2 a, vec2 b) { return hf_irw(vec2(hf_rand(a.x, b.x), hf_rand(a.y, b.y)), a, b); }
vec2 hf_irsub(vec2 a, vec2 b) { return hf_irw(vec2(hf_rsub(a.x, b.y), hf_rsub(a.y, b.x)), a, b); }
vec2 hf_ilt(vec2 a, vec2 b) { return a.y < b.x ? vec2(1.0) : (a.x >= b.y ? vec2(0.0) : vec2(0.0, 1.0)); }
vec2 hf_ile(vec2 a, vec2 b) { return a.y <= b.x ? vec2(1.0) : (a.x > b.y ? vec2(0.0) : vec2(0.0, 1.0)); }
vec2 hf_ieq(vec2 a, vec2 b) {
  vec2 d = vec2(a.x - b.y, a.y - b.x);
  if (d.x > -HF_EPS && d.y < HF_EPS) return vec2(1.0);
  if (d.x >= HF_EPS || d.y <= -HF_EPS) return vec2(0.0);
  return vec2(0.0, 1.0);
}
vec2 hf_ine(vec2 a, vec2 b) { vec2 e = hf_ieq(a, b); return vec2(1.0 - e.y, 1.0 - e.x); }
vec2 hf_iand(vec2 a, vec2 b) {
  int ta = hf_itruth(a), tb = hf_itruth(b);
  return hf_ibool((ta == 0 || tb == 0) ? 0 : ((ta == 1 && tb == 1) ? 1 : 2));
}
vec2 hf_ior(vec2 a, vec2 b) {
  int ta = hf_itruth(a), tb = hf_itruth(b);
  return hf_ibool((ta == 1 || tb == 1) ? 1 : ((ta == 0 && tb == 0) ? 0 : 2));
}
vec2 hf_inot(vec2 a) { int t = hf_itruth(a); return hf_ibool(t == 2 ? 2 : 1 - t); }
vec2 hf_iselect(vec2 c, vec2 a, vec2 b) {
  int t = hf_itruth(c);
  return t == 1 ? a : (t == 0 ? b : hf_ihull(a, b));
}
