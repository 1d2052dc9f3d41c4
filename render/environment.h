// The environment seen by reflected and refracted rays that leave the scene: a textured box
// (cube map: six square faces from a folder of images or from one strip or cross image) or, when
// none is given, a procedural default (sky gradient over a checkered ground) so a bare scene still
// has something to reflect. The lookup is written out here (face choice, bilinear filter) and
// mirrored exactly in gpu/shaders/environment.glsl, so both backends see the same colours.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "render/constants.h"
#include "render/vec.h"

namespace frep {

// Face order +X, -X, +Y, -Y, +Z, -Z; each face size x size RGB floats, row 0 at the top.
struct EnvironmentMap {
  int size = 0;
  std::array<std::vector<float>, 6> faces;
  bool empty() const { return size == 0; }
};

// Texels that are NaN or inf read as 0 on both backends (a bilinear lookup touching one would
// otherwise be NaN on the CPU and whatever the GPU's filter makes of it). Returns the number
// of texels with such a channel.
inline long replaceNonFinite(EnvironmentMap& env) {
  long n = 0;
  for (std::vector<float>& f : env.faces)
    for (size_t i = 0; i + 2 < f.size(); i += 3) {
      bool bad = false;
      for (size_t k = i; k < i + 3; ++k)
        if (!std::isfinite(f[k])) f[k] = 0.0f, bad = true;
      n += bad;
    }
  return n;
}

// Face index and (u, v) in [0, 1] (v = 0 at the image's top row) for direction d.
inline int cubeFace(Vec3 d, float& u, float& v) {
  float ax = std::fabs(d[0]), ay = std::fabs(d[1]), az = std::fabs(d[2]);
  int face;
  float sc, tc, ma;
  if (ax >= ay && ax >= az) {
    face = d[0] >= 0 ? 0 : 1;
    ma = ax;
    sc = d[0] >= 0 ? -d[2] : d[2];
    tc = -d[1];
  } else if (ay >= az) {
    face = d[1] >= 0 ? 2 : 3;
    ma = ay;
    sc = d[0];
    tc = d[1] >= 0 ? d[2] : -d[2];
  } else {
    face = d[2] >= 0 ? 4 : 5;
    ma = az;
    sc = d[2] >= 0 ? d[0] : -d[0];
    tc = -d[1];
  }
  u = 0.5f * (sc / ma + 1.0f);
  v = 0.5f * (tc / ma + 1.0f);
  return face;
}

inline Vec3 sampleFace(const EnvironmentMap& env, int face, float u, float v) {
  const int n = env.size;
  float x = std::clamp(u * n - 0.5f, 0.0f, n - 1.0f), y = std::clamp(v * n - 0.5f, 0.0f, n - 1.0f);
  int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  int x1 = std::min(x0 + 1, n - 1), y1 = std::min(y0 + 1, n - 1);
  float fx = x - x0, fy = y - y0;
  const std::vector<float>& f = env.faces[face];
  Vec3 c{};
  for (int k = 0; k < 3; ++k) {
    float a = f[3 * (y0 * n + x0) + k] * (1 - fx) + f[3 * (y0 * n + x1) + k] * fx;
    float b = f[3 * (y1 * n + x0) + k] * (1 - fx) + f[3 * (y1 * n + x1) + k] * fx;
    c[k] = a * (1 - fy) + b * fy;
  }
  return c;
}

// The procedural default: a sky gradient above the horizon and a checkered ground below.
inline Vec3 proceduralEnvironment(Vec3 d) {
  if (d.y < kEnvHorizon) {
    float s = -1.0f / d.y;
    float gx = d.x * s * kEnvCheckerScale, gz = d.z * s * kEnvCheckerScale;
    int check = (static_cast<int>(std::floor(gx)) + static_cast<int>(std::floor(gz))) & 1;
    float fade = std::clamp(-d.y * kEnvGroundFade, 0.0f, 1.0f);
    Vec3 tile = check ? kEnvTileLight : kEnvTileDark;
    return tile * fade + kEnvHaze * (1.0f - fade);
  }
  float t = std::clamp(d.y, 0.0f, 1.0f);
  return kEnvSkyLow * (1.0f - t) + kEnvSkyHigh * t;
}

inline Vec3 environmentColor(const EnvironmentMap& env, Vec3 d) {
  if (env.empty()) return proceduralEnvironment(d);
  float u, v;
  int face = cubeFace(d, u, v);
  return sampleFace(env, face, u, v);
}

}  // namespace frep
