// The environment seen by secondary rays that leave the scene: render/environment.h line by
// line. u_envSize == 0: the procedural default (sky gradient over a checkered ground); else a
// cube map, six faces +X -X +Y -Y +Z -Z as the layers of a 2D array texture (row 0 = the image's
// top row), sampled with texelFetch and the same manual bilinear filter as frep::sampleFace.
// HF_ENV_*: render/constants.h (the constants prelude, gpu/shader_sources.h).
uniform int u_envSize;
uniform sampler2DArray u_envTex;

// frep::cubeFace.
int cubeFace(vec3 d, out float u, out float v) {
  float ax = abs(d.x), ay = abs(d.y), az = abs(d.z);
  int face;
  float sc, tc, ma;
  if (ax >= ay && ax >= az) {
    face = d.x >= 0.0 ? 0 : 1;
    ma = ax;
    sc = d.x >= 0.0 ? -d.z : d.z;
    tc = -d.y;
  } else if (ay >= az) {
    face = d.y >= 0.0 ? 2 : 3;
    ma = ay;
    sc = d.x;
    tc = d.y >= 0.0 ? d.z : -d.z;
  } else {
    face = d.z >= 0.0 ? 4 : 5;
    ma = az;
    sc = d.z >= 0.0 ? d.x : -d.x;
    tc = -d.y;
  }
  u = 0.5 * (sc / ma + 1.0);
  v = 0.5 * (tc / ma + 1.0);
  return face;
}

// frep::sampleFace.
vec3 sampleFace(int face, float u, float v) {
  int n = u_envSize;
  float x = clamp(u * float(n) - 0.5, 0.0, float(n - 1));
  float y = clamp(v * float(n) - 0.5, 0.0, float(n - 1));
  int x0 = int(x), y0 = int(y);
  int x1 = min(x0 + 1, n - 1), y1 = min(y0 + 1, n - 1);
  float fx = x - float(x0), fy = y - float(y0);
  vec3 c00 = texelFetch(u_envTex, ivec3(x0, y0, face), 0).rgb;
  vec3 c10 = texelFetch(u_envTex, ivec3(x1, y0, face), 0).rgb;
  vec3 c01 = texelFetch(u_envTex, ivec3(x0, y1, face), 0).rgb;
  vec3 c11 = texelFetch(u_envTex, ivec3(x1, y1, face), 0).rgb;
  vec3 a = c00 * (1.0 - fx) + c10 * fx;
  vec3 b = c01 * (1.0 - fx) + c11 * fx;
  return a * (1.0 - fy) + b * fy;
}

// frep::proceduralEnvironment.
vec3 proceduralEnvironment(vec3 d) {
  if (d.y < HF_ENV_HORIZON) {
    float s = -1.0 / d.y;
    float gx = d.x * s * HF_ENV_CHECKER_SCALE, gz = d.z * s * HF_ENV_CHECKER_SCALE;
    int check = (int(floor(gx)) + int(floor(gz))) & 1;
    float fade = clamp(-d.y * HF_ENV_GROUND_FADE, 0.0, 1.0);
    vec3 tile = check != 0 ? HF_ENV_TILE_LIGHT : HF_ENV_TILE_DARK;
    return tile * fade + HF_ENV_HAZE * (1.0 - fade);
  }
  float t = clamp(d.y, 0.0, 1.0);
  return HF_ENV_SKY_LOW * (1.0 - t) + HF_ENV_SKY_HIGH * t;
}

vec3 environmentColor(vec3 d) {
  if (u_envSize == 0) return proceduralEnvironment(d);
  float u, v;
  int face = cubeFace(d, u, v);
  return sampleFace(face, u, v);
}
