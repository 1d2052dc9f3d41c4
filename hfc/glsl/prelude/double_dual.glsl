// hfc GLSL prelude, double gradient form (hf_gradient_d): the dual helpers of dual.glsl
// overloaded for dvec4(d/dx, d/dy, d/dz, value), on the double value helpers of double.glsl
// (whose exp and log are range-reduced and whose trigonometric and hyperbolic functions run
// in float). For the normal at a hit whose float gradient is not finite.
dvec4 hf_dc(double v) { return dvec4(0.0LF, 0.0LF, 0.0LF, v); }
dvec4 hf_dchain(dvec4 a, double v, double dv) { return dvec4(a.xyz * dv, v); }
dvec4 hf_dmul(dvec4 a, dvec4 b) { return dvec4(a.xyz * b.w + b.xyz * a.w, a.w * b.w); }
dvec4 hf_ddiv(dvec4 a, dvec4 b) {
  double v = hf_div(a.w, b.w);
  return dvec4((a.xyz - v * b.xyz) / b.w, v);
}
dvec4 hf_dsquare(dvec4 a) { return dvec4(2.0LF * a.w * a.xyz, a.w * a.w); }
dvec4 hf_dsqrt(dvec4 a) {
  double s = hf_sqrt(a.w);
  return dvec4(a.xyz * (0.5LF / s), s);
}
dvec4 hf_dexp(dvec4 a) { double e = hf_exp(a.w); return hf_dchain(a, e, e); }
dvec4 hf_dlog(dvec4 a) { return hf_dchain(a, hf_log(a.w), 1.0LF / a.w); }
dvec4 hf_dlog10(dvec4 a) { return hf_dchain(a, hf_log10(a.w), 0.43429448190325182LF / a.w); }
dvec4 hf_dsin(dvec4 a) { return hf_dchain(a, hf_sin(a.w), hf_cos(a.w)); }
dvec4 hf_dcos(dvec4 a) { return hf_dchain(a, hf_cos(a.w), -hf_sin(a.w)); }
dvec4 hf_dtan(dvec4 a) { double t = hf_tan(a.w); return hf_dchain(a, t, 1.0LF + t * t); }
dvec4 hf_dasin(dvec4 a) { return hf_dchain(a, hf_asin(a.w), 1.0LF / sqrt(1.0LF - a.w * a.w)); }
dvec4 hf_dacos(dvec4 a) { return hf_dchain(a, hf_acos(a.w), -1.0LF / sqrt(1.0LF - a.w * a.w)); }
dvec4 hf_datan(dvec4 a) { return hf_dchain(a, hf_atan(a.w), 1.0LF / (1.0LF + a.w * a.w)); }
dvec4 hf_datan2(dvec4 y, dvec4 x) {
  double r2 = x.w * x.w + y.w * y.w;
  dvec3 d = r2 > 0.0LF ? (x.w * y.xyz - y.w * x.xyz) / r2 : dvec3(0.0LF);
  return dvec4(d, hf_atan2(y.w, x.w));
}
dvec4 hf_dsinh(dvec4 a) { return hf_dchain(a, hf_sinh(a.w), hf_cosh(a.w)); }
dvec4 hf_dcosh(dvec4 a) { return hf_dchain(a, hf_cosh(a.w), hf_sinh(a.w)); }
dvec4 hf_dtanh(dvec4 a) { double t = hf_tanh(a.w); return hf_dchain(a, t, 1.0LF - t * t); }
dvec4 hf_dabs(dvec4 a) { return a.w < 0.0LF ? -a : a; }
dvec4 hf_dmin(dvec4 a, dvec4 b) { return a.w <= b.w ? a : b; }
dvec4 hf_dmax(dvec4 a, dvec4 b) { return a.w >= b.w ? a : b; }
dvec4 hf_dfrac(dvec4 a) { return dvec4(a.xyz, hf_frac(a.w)); }
dvec4 hf_dfmod(dvec4 a, dvec4 b) {
  double k = trunc(a.w / b.w);
  return dvec4(a.xyz - k * b.xyz, a.w - b.w * k);
}
dvec4 hf_dpow(dvec4 a, dvec4 b) {
  double v = hf_pow(a.w, b.w);
  bool integral = b.w - floor(b.w) < 1e-6LF;
  double n = floor(abs(b.w) + 0.5LF);
  n = b.w < 0.0LF ? -n : n;
  dvec3 di = a.w != 0.0LF ? (n * v / a.w) * a.xyz : (n == 1.0LF ? a.xyz : dvec3(0.0LF));
  dvec3 dr = v * (b.xyz * hf_log(a.w) + b.w * a.xyz / a.w);
  dvec3 d = integral ? di : dr;
  return dvec4((abs(a.w) < 1e-6LF && b.w > 1e-6LF) ? (n == 1.0LF && integral ? a.xyz : dvec3(0.0LF)) : d, v);
}
// The R-functions as the CPU's gradient evaluator takes them, (1 +- a/r) a' + (1 +- b/r) b':
// where one operand dominates, its coefficient is exactly 0 instead of a difference of two
// huge terms (a' + (a/r) a'), whose rounding noise would swamp the other operand's gradient.
dvec2 hf_dradial(double a, double b) {
  double r = sqrt(a * a + b * b);
  return r > 0.0LF ? dvec2(a / r, b / r) : dvec2(0.0LF);
}
dvec4 hf_dror(dvec4 a, dvec4 b) {
  dvec2 k = hf_dradial(a.w, b.w);
  return dvec4((1.0LF + k.x) * a.xyz + (1.0LF + k.y) * b.xyz, hf_ror(a.w, b.w));
}
dvec4 hf_drand(dvec4 a, dvec4 b) {
  dvec2 k = hf_dradial(a.w, b.w);
  return dvec4((1.0LF - k.x) * a.xyz + (1.0LF - k.y) * b.xyz, hf_rand(a.w, b.w));
}
dvec4 hf_drsub(dvec4 a, dvec4 b) {
  dvec2 k = hf_dradial(a.w, b.w);
  return dvec4((1.0LF - k.x) * a.xyz + (-1.0LF - k.y) * b.xyz, hf_rsub(a.w, b.w));
}
