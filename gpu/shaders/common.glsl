// Shared by every pass: pixel addressing (rows top-down as frep::Frame, GL rows bottom-up),
// primary rays and box clipping with exactly the formulas of render/camera.h.
uniform ivec2 u_size;                  // image width, height
uniform ivec4 u_window;  // the rendered window (x, y from the top, width, height) of the image
uniform vec3 u_eye, u_forward, u_right, u_up;
uniform float u_tanHalfFov, u_aspect;
uniform vec3 u_boxMin, u_boxMax;

const float HF_INF = uintBitsToFloat(0x7F800000u);

// The image pixel (px, py) of this fragment, py counting rows from the top. The targets hold
// the window only: fragment (gx, gy) is window pixel (gx, height - 1 - gy).
ivec2 pixelCoord() {
  ivec2 g = ivec2(gl_FragCoord.xy);
  return ivec2(u_window.x + g.x, u_window.y + u_window.w - 1 - g.y);
}

// frep::safeNormalize: unchanged when the length is zero.
vec3 safeNormalize(vec3 a) {
  float l = sqrt(dot(a, a));
  return l > 0.0 ? a * (1.0 / l) : a;
}

// frep::primaryDirection.
vec3 primaryDirection(ivec2 px) {
  float u = (2.0 * (float(px.x) + 0.5) / float(u_size.x) - 1.0) * u_tanHalfFov * u_aspect;
  float v = (1.0 - 2.0 * (float(px.y) + 0.5) / float(u_size.y)) * u_tanHalfFov;
  return safeNormalize(u_forward + (u_right * u + u_up * v));
}

// frep::clipToBox: std::max/std::min spelled out so NaN slabs behave as on the CPU.
bool clipToBox(vec3 o, vec3 d, out float t0, out float t1) {
  t0 = 0.0;
  t1 = HF_INF;
  for (int k = 0; k < 3; ++k) {
    float inv = 1.0 / d[k];
    float ta = (u_boxMin[k] - o[k]) * inv, tb = (u_boxMax[k] - o[k]) * inv;
    if (ta > tb) {
      float tmp = ta;
      ta = tb;
      tb = tmp;
    }
    t0 = (t0 < ta) ? ta : t0;
    t1 = (tb < t1) ? tb : t1;
  }
  return t0 <= t1;
}
