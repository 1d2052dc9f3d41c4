// Outward unit normal n = -normalize(grad f): the exact gradient form by default, central
// differences (h = 1e-3 world units per axis, the paper's way) when u_normalMode == 1.
uniform int u_normalMode;

vec3 surfaceNormal(vec3 p) {
  vec3 g;
  if (u_normalMode == 1) {
    const float h = 1e-3;
    g = vec3(hf_value(p + vec3(h, 0.0, 0.0)) - hf_value(p - vec3(h, 0.0, 0.0)),
             hf_value(p + vec3(0.0, h, 0.0)) - hf_value(p - vec3(0.0, h, 0.0)),
             hf_value(p + vec3(0.0, 0.0, h)) - hf_value(p - vec3(0.0, 0.0, h))) / (2.0 * h);
  } else {
    g = hf_gradient(p).xyz;
  }
  return -safeNormalize(g);
}
