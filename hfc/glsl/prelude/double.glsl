// hfc GLSL prelude, double value form (hf_value_d): HyperFun's operators in double, for the
// re-evaluation of a float sample that has no finite value (docs/ray_methods.md, "Float
// overflow"). GLSL 4.50 has double +, -, *, /, sqrt, abs, min, max, floor, ceil, trunc, mod,
// frexp and ldexp, but no double exp, log, trigonometric or hyperbolic functions: exp and
// log keep double's range through frexp/ldexp with the float function on the reduced
// argument; sin, cos, tan, asin, acos, atan, sinh, cosh, tanh and atan2 run in float.
bool hf_truth(double v) { return abs(v) >= 1e-6LF; }
double hf_nan_d() { return double(hf_nan()); }
double hf_div(double a, double b) { return abs(b) >= 1e-6LF ? a / b : hf_nan_d(); }
double hf_sqrt(double a) { return a >= 0.0LF ? sqrt(a) : hf_nan_d(); }
// log a = log m + e ln 2 with a = m 2^e, m in [0.5, 1)
double hf_log(double a) {
  if (!(a > 0.0LF)) return hf_nan_d();
  if (isinf(a)) return a;
  int e;
  double m = frexp(a, e);
  return double(log(float(m))) + double(e) * 0.69314718055994531LF;
}
// exp a = 2^k exp(r) with k = floor(a / ln 2), r = a - k ln 2 in [0, ln 2)
double hf_exp(double a) {
  if (isnan(a)) return a;
  double k = floor(clamp(a, -1100.0LF, 1100.0LF) * 1.4426950408889634LF);
  double r = a - k * 0.69314718055994531LF;
  return ldexp(double(exp(float(r))), int(k));
}
double hf_log10(double a) { return hf_log(a) * 0.43429448190325182LF; }
double hf_powi(double a, int n) {
  double a2 = a * a, a4 = a2 * a2, a8 = a4 * a4;
  double r = ((n & 1) != 0 ? a : 1.0LF) * ((n & 2) != 0 ? a2 : 1.0LF);
  return r * ((n & 4) != 0 ? a4 : 1.0LF) * ((n & 8) != 0 ? a8 : 1.0LF);
}
double hf_pow(double a, double b) {
  bool integral = b - floor(b) < 1e-6LF;
  double nf = floor(abs(b) + 0.5LF);
  int n = int(min(nf, 16.0LF));
  double big = hf_exp((integral ? nf : b) * hf_log(integral ? abs(a) : a));
  big = (integral && a < 0.0LF && mod(nf, 2.0LF) == 1.0LF) ? -big : big;
  double r = (integral && n < 16) ? hf_powi(a, n) : big;
  r = (integral && b < 0.0LF) ? 1.0LF / r : r;
  return (abs(a) < 1e-6LF && b > 1e-6LF) ? 0.0LF : r;
}
double hf_ror(double a, double b) {
  double s = a + b, r = sqrt(a * a + b * b);
  return s >= 0.0LF ? s + r : (-2.0LF * a * b) / (r - s);
}
double hf_rand(double a, double b) {
  double s = a + b, r = sqrt(a * a + b * b);
  return s <= 0.0LF ? s - r : (2.0LF * a * b) / (r + s);
}
double hf_rsub(double a, double b) {
  double s = a - b, r = sqrt(a * a + b * b);
  return s <= 0.0LF ? s - r : (-2.0LF * a * b) / (r + s);
}
double hf_fmod(double a, double b) { return b != 0.0LF ? a - b * trunc(a / b) : hf_nan_d(); }
double hf_frac(double a) { return a - trunc(a); }
double hf_round(double a) { return floor(a + 0.5LF); }
double hf_sin(double a) { return double(sin(float(a))); }
double hf_cos(double a) { return double(cos(float(a))); }
double hf_tan(double a) { return double(tan(float(a))); }
double hf_asin(double a) { return double(asin(float(a))); }
double hf_acos(double a) { return double(acos(float(a))); }
double hf_atan(double a) { return double(atan(float(a))); }
double hf_sinh(double a) { return double(sinh(float(a))); }
double hf_cosh(double a) { return double(cosh(float(a))); }
double hf_tanh(double a) { return double(hf_tanh(float(a))); }
// both arguments scaled by one power of two into float's range: the angle is the same
double hf_atan2(double y, double x) {
  int e;
  frexp(max(abs(x), abs(y)), e);
  return double(hf_atan2(float(ldexp(y, -e)), float(ldexp(x, -e))));
}
int hf_index(double i, int n) { return clamp(int(floor(i + 0.5LF)) - 1, 0, n - 1); }
bool hf_index_ok(double i, int n) { double e = floor(i + 0.5LF); return e >= 1.0LF && e <= double(n); }
