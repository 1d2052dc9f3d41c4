// hfc GLSL prelude, gradient form: forward-mode duals vec4(d/dx, d/dy, d/dz, value).
vec4 hf_dc(float v) { return vec4(0.0, 0.0, 0.0, v); }
vec4 hf_dchain(vec4 a, float v, float dv) { return vec4(a.xyz * dv, v); }
vec4 hf_dmul(vec4 a, vec4 b) { return vec4(a.xyz * b.w + b.xyz * a.w, a.w * b.w); }
vec4 hf_ddiv(vec4 a, vec4 b) {
  float v = hf_div(a.w, b.w);
  return vec4((a.xyz - v * b.xyz) / b.w, v);
}
vec4 hf_dsquare(vec4 a) { return vec4(2.0 * a.w * a.xyz, a.w * a.w); }
vec4 hf_dsqrt(vec4 a) {
  float s = hf_sqrt(a.w);
  return vec4(a.xyz * (0.5 / s), s);
}
vec4 hf_dexp(vec4 a) { float e = exp(a.w); return hf_dchain(a, e, e); }
vec4 hf_dlog(vec4 a) { return hf_dchain(a, hf_log(a.w), 1.0 / a.w); }
vec4 hf_dlog10(vec4 a) { return hf_dchain(a, hf_log10(a.w), 0.434294482 / a.w); }
vec4 hf_dsin(vec4 a) { return hf_dchain(a, sin(a.w), cos(a.w)); }
vec4 hf_dcos(vec4 a) { return hf_dchain(a, cos(a.w), -sin(a.w)); }
vec4 hf_dtan(vec4 a) { float t = tan(a.w); return hf_dchain(a, t, 1.0 + t * t); }
vec4 hf_dasin(vec4 a) { return hf_dchain(a, asin(a.w), 1.0 / sqrt(1.0 - a.w * a.w)); }
vec4 hf_dacos(vec4 a) { return hf_dchain(a, acos(a.w), -1.0 / sqrt(1.0 - a.w * a.w)); }
vec4 hf_datan(vec4 a) { return hf_dchain(a, atan(a.w), 1.0 / (1.0 + a.w * a.w)); }
vec4 hf_datan2(vec4 y, vec4 x) {
  float r2 = x.w * x.w + y.w * y.w;
  vec3 d = r2 > 0.0 ? (x.w * y.xyz - y.w * x.xyz) / r2 : vec3(0.0);
  return vec4(d, hf_atan2(y.w, x.w));
}
vec4 hf_dsinh(vec4 a) { return hf_dchain(a, sinh(a.w), cosh(a.w)); }
vec4 hf_dcosh(vec4 a) { return hf_dchain(a, cosh(a.w), sinh(a.w)); }
vec4 hf_dtanh(vec4 a) { float t = hf_tanh(a.w); return hf_dchain(a, t, 1.0 - t * t); }
vec4 hf_dabs(vec4 a) { return a.w < 0.0 ? -a : a; }
vec4 hf_dmin(vec4 a, vec4 b) { return a.w <= b.w ? a : b; }
vec4 hf_dmax(vec4 a, vec4 b) { return a.w >= b.w ? a : b; }
vec4 hf_dfrac(vec4 a) { return vec4(a.xyz, hf_frac(a.w)); }
vec4 hf_dfmod(vec4 a, vec4 b) {
  float k = trunc(a.w / b.w);
  return vec4(a.xyz - k * b.xyz, a.w - b.w * k);
}
// HyperFun '^': integer exponents give n a^(n-1) a' (= n v / a a'); real ones
// v (b' ln a + b a' / a).
vec4 hf_dpow(vec4 a, vec4 b) {
  float v = hf_pow(a.w, b.w);
  bool integral = b.w - floor(b.w) < HF_EPS;
  float n = floor(abs(b.w) + 0.5);
  n = b.w < 0.0 ? -n : n;
  vec3 di = a.w != 0.0 ? (n * v / a.w) * a.xyz : (n == 1.0 ? a.xyz : vec3(0.0));
  vec3 dr = v * (b.xyz * log(a.w) + b.w * a.xyz / a.w);
  vec3 d = integral ? di : dr;
  return vec4((abs(a.w) < HF_EPS && b.w > HF_EPS) ? (n == 1.0 && integral ? a.xyz : vec3(0.0)) : d, v);
}
vec4 hf_dror(vec4 a, vec4 b) {
  float r = sqrt(a.w * a.w + b.w * b.w);
  vec3 dr = r > 0.0 ? (a.w * a.xyz + b.w * b.xyz) / r : vec3(0.0);
  return vec4(a.xyz + b.xyz + dr, hf_ror(a.w, b.w));
}
vec4 hf_drand(vec4 a, vec4 b) {
  float r = sqrt(a.w * a.w + b.w * b.w);
  vec3 dr = r > 0.0 ? (a.w * a.xyz + b.w * b.xyz) / r : vec3(0.0);
  return vec4(a.xyz + b.xyz - dr, hf_rand(a.w, b.w));
}
vec4 hf_drsub(vec4 a, vec4 b) {
  float r = sqrt(a.w * a.w + b.w * b.w);
  vec3 dr = r > 0.0 ? (a.w * a.xyz + b.w * b.xyz) / r : vec3(0.0);
  return vec4(a.xyz - b.xyz - dr, hf_rsub(a.w, b.w));
}
