// Blinn-Phong and the background: render/shading.h line by line. HF_MAX_LIGHTS:
// frep::kMaxLights (the constants prelude, gpu/shader_sources.h).
uniform vec3 u_matColor;
uniform float u_ambient, u_diffuse, u_specular, u_shininess;
uniform int u_lightCount;
uniform vec3 u_lightPos[HF_MAX_LIGHTS];
uniform vec3 u_lightColor[HF_MAX_LIGHTS];
uniform vec3 u_background, u_backgroundTop;

// clamp(c, 0, 1) that keeps a NaN channel NaN, as std::clamp and glm::clamp do on the CPU
// (GLSL leaves clamp of NaN undefined): the frame's NaN count and its replacement by 0 then
// happen on the read-back, the same as on the CPU (frep::makeColorFinite).
vec3 clampColor(vec3 c) { return mix(clamp(c, 0.0, 1.0), c, isnan(c)); }

vec3 backgroundColor(vec3 d) {
  float t = clamp(0.5 * (d.y + 1.0), 0.0, 1.0);
  return u_background * (1.0 - t) + u_backgroundTop * t;
}

// shadowed: bit i set = light i blocked (shadow pass).
vec3 shadeBlinnPhong(vec3 p, vec3 n, vec3 d, vec3 base, int shadowed) {
  if (dot(n, d) > 0.0) n = -n;  // seen from inside (box-clipped solid)
  vec3 c = base * u_ambient;
  vec3 v = -d;
  for (int i = 0; i < u_lightCount; ++i) {
    if ((shadowed & (1 << i)) != 0) continue;
    vec3 l = safeNormalize(u_lightPos[i] - p);
    vec3 h = safeNormalize(l + v);
    float diff = max(0.0, dot(n, l));
    float spec = diff > 0.0 ? pow(max(0.0, dot(n, h)), u_shininess) : 0.0;
    c += u_lightColor[i] * (u_diffuse * diff * base + u_specular * spec);
  }
  return clampColor(c);
}
