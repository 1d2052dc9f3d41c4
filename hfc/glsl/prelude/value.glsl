// hfc GLSL prelude, value form: HyperFun's operators in float (hyperfun-language.md section 5).
#define HF_EPS 1e-6
bool hf_truth(float v) { return abs(v) >= HF_EPS; }
// Run-time domain errors give NaN (no value: outside), as the CPU evaluators and the original
// interpreter (docs/ray_methods.md): division by |b| < EPS, mod by 0, sqrt and log outside
// their domains, an index outside its array.
float hf_nan() { return uintBitsToFloat(0x7fc00000u); }
float hf_div(float a, float b) { return abs(b) >= HF_EPS ? a / b : hf_nan(); }
float hf_sqrt(float a) { return a >= 0.0 ? sqrt(a) : hf_nan(); }
float hf_log(float a) { return a > 0.0 ? log(a) : hf_nan(); }
// HyperFun '^': integral exponents (within EPS above an integer) by multiplication: exact
// products for n < 16 (binary powering unrolled into selects), exp/log past that (the CPU
// switches to libm past 4096); real exponents exp(b log a). No loops, no branches and one
// exp/log pair: Mesa's compile time explodes on chains of loops or branches.
float hf_powi(float a, int n) {
  float a2 = a * a, a4 = a2 * a2, a8 = a4 * a4;
  float r = ((n & 1) != 0 ? a : 1.0) * ((n & 2) != 0 ? a2 : 1.0);
  return r * ((n & 4) != 0 ? a4 : 1.0) * ((n & 8) != 0 ? a8 : 1.0);
}
float hf_pow(float a, float b) {
  bool integral = b - floor(b) < HF_EPS;
  float nf = floor(abs(b) + 0.5);
  int n = int(min(nf, 16.0));
  float big = exp((integral ? nf : b) * log(integral ? abs(a) : a));
  big = (integral && a < 0.0 && mod(nf, 2.0) == 1.0) ? -big : big;
  float r = (integral && n < 16) ? hf_powi(a, n) : big;
  r = (integral && b < 0.0) ? 1.0 / r : r;
  return (abs(a) < HF_EPS && b > HF_EPS) ? 0.0 : r;
}
// R-functions without cancellation (hfc/batch/run_kernels.h explains the two forms).
float hf_ror(float a, float b) {
  float s = a + b, r = sqrt(a * a + b * b);
  return s >= 0.0 ? s + r : (-2.0 * a * b) / (r - s);
}
float hf_rand(float a, float b) {
  float s = a + b, r = sqrt(a * a + b * b);
  return s <= 0.0 ? s - r : (2.0 * a * b) / (r + s);
}
float hf_rsub(float a, float b) {
  float s = a - b, r = sqrt(a * a + b * b);
  return s <= 0.0 ? s - r : (-2.0 * a * b) / (r + s);
}
float hf_fmod(float a, float b) { return b != 0.0 ? a - b * trunc(a / b) : hf_nan(); }
float hf_frac(float a) { return a - trunc(a); }
float hf_round(float a) { return floor(a + 0.5); }
float hf_log10(float a) { return hf_log(a) * 0.434294482; }
float hf_tanh(float a) { return tanh(clamp(a, -15.0, 15.0)); }
float hf_atan2(float y, float x) {
  if (x == 0.0) return y > 0.0 ? 1.57079633 : (y < 0.0 ? -1.57079633 : 0.0);
  return atan(y, x);
}
int hf_index(float i, int n) { return clamp(int(floor(i + 0.5)) - 1, 0, n - 1); }
bool hf_index_ok(float i, int n) { float e = floor(i + 0.5); return e >= 1.0 && e <= float(n); }
