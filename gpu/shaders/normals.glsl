// Outward unit normal n = -normalize(grad f): the exact gradient form by default, central
// differences (h = HF_CENTRAL_H = frep::kCentralStep, 1e-3 world units per axis, the paper's
// way) when u_normalMode == 1.
uniform int u_normalMode;

vec3 surfaceNormal(vec3 p) {
  vec3 g;
  if (u_normalMode == 1) {
    const float h = HF_CENTRAL_H;
    float v[6];
    for (int i = 0; i < 6; ++i) {  // one call site: +x, -x, +y, -y, +z, -z
      vec3 e = vec3(0.0);
      e[i / 2] = (i % 2 == 0) ? h : -h;
      v[i] = hf_value(p + e);
    }
    g = vec3(v[0] - v[1], v[2] - v[3], v[4] - v[5]) / (2.0 * h);
  } else {
    g = hf_gradient(p).xyz;
  }
#if defined(HF_DOUBLE_VALUE)
  // docs/ray_methods.md, "Float overflow": no finite float gradient, so the double one,
  // normalised in double (the CPU's too)
  if (any(isnan(g)) || any(isinf(g))) {
    dvec3 gd = hf_gradient_d(dvec3(p)).xyz;
    double l = length(gd);
    g = l > 0.0LF ? vec3(gd / l) : vec3(hf_nan());
  }
#endif
  return -safeNormalize(g);
}
