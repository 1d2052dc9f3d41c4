// hfc GLSL prelude, value form: HyperFun's operators in float (hyperfun-language.md section 5).
#define HF_EPS 1e-6
bool hf_truth(float v) { return abs(v) >= HF_EPS; }
// a^n, n >= 0, by repeated multiplication (as the CPU: a libm power past 4096 factors). A loop
// with a bound the compiler can see, as in binary powering, gets unrolled and costs Mesa tens
// of seconds per shader.
float hf_powi(float a, int n) {
  if (n > 4096) {
    float m = exp2(float(n) * log2(abs(a)));
    return (a < 0.0 && (n & 1) == 1) ? -m : m;
  }
  float r = 1.0;
  for (int i = 0; i < n; ++i) r *= a;
  return r;
}
float hf_pow(float a, float b) {
  if (abs(a) < HF_EPS && b > HF_EPS) return 0.0;
  if (b - floor(b) < HF_EPS) {
    float r = hf_powi(a, int(floor(abs(b) + 0.5)));
    return b < 0.0 ? 1.0 / r : r;
  }
  return exp(b * log(a));
}
float hf_ror(float a, float b) { return a + b + sqrt(a * a + b * b); }
float hf_rand(float a, float b) { return a + b - sqrt(a * a + b * b); }
float hf_rsub(float a, float b) { return a - b - sqrt(a * a + b * b); }
float hf_fmod(float a, float b) { return a - b * trunc(a / b); }
float hf_frac(float a) { return a - trunc(a); }
float hf_round(float a) { return floor(a + 0.5); }
float hf_log10(float a) { return log(a) * 0.434294482; }
float hf_tanh(float a) { return tanh(clamp(a, -15.0, 15.0)); }
float hf_atan2(float y, float x) {
  if (x == 0.0) return y > 0.0 ? 1.57079633 : (y < 0.0 ? -1.57079633 : 0.0);
  return atan(y, x);
}
int hf_index(float i, int n) { return clamp(int(floor(i + 0.5)) - 1, 0, n - 1); }
