// A scene: everything a render needs besides the model. Every field has a default, so a bare
// .hf file renders (camera framing the bounding box, one light, default material). Read from a
// small text file next to the model (scene_file.h).
#pragma once

#include <string>
#include <vector>

#include "hfc/methods/ray_method.h"
#include "render/vec.h"

namespace frep {

// The ray-surface method: hfc's type, passed unchanged to both backends.
using Method = hfc::RayMethod;
constexpr const char* methodName(Method m) { return hfc::rayMethodName(m); }

enum class NormalMode { Gradient, CentralDifference };

struct Camera {
  Vec3 eye{0, 0, 30};
  Vec3 target{0, 0, 0};
  Vec3 up{0, 1, 0};
  float fovDeg = 40.0f;   // vertical field of view
  bool autoFrame = true;  // true: eye/target derived from the bounding box (no camera given)
};

struct Light {
  Vec3 position{30, 40, 50};
  Vec3 color{1, 1, 1};
};

struct Material {
  Vec3 color{0.8f, 0.6f, 0.3f};  // used when the model sets no s[1..3]
  float ambient = 0.15f;
  float diffuse = 0.75f;
  float specular = 0.4f;
  float shininess = 32.0f;
  float reflectivity = 0.0f;
  float transparency = 0.0f;
  float ior = 1.5f;
};

struct MethodParams {
  Method method = Method::Approx;
  float step = 0.05f;       // uniform sign-search step, in world units along the ray
  float tolerance = 1e-4f;  // root tolerance in t (world units)
  int maxSteps = 4096;      // cap on sign-search steps per ray
  int intervalStack = 32;   // interval bisection stack depth
  int signGrid = 64;        // CPU sign search: sign-grid cells on the box's long side (0 = off)
  bool prune = true;        // CPU approx: each sign-grid cell runs its own pruned tape
  NormalMode normals = NormalMode::Gradient;
};

// A rectangle of the image in pixels, rows counted from the top.
struct PixelWindow {
  int x = 0, y = 0, width = 0, height = 0;
  bool empty() const { return width <= 0 || height <= 0; }
  bool operator==(const PixelWindow&) const = default;
};

// A model parameter's slider range in the viewer (`param.range = k lo hi`): a[index] in
// [lo, hi]; parameters without one get -10..10. No effect on a render.
struct ParamRange {
  int index = 1;
  double lo = -10, hi = 10;
};

struct Scene {
  std::string modelPath;
  std::vector<double> params;           // a[1..M]; missing entries are 0
  std::vector<ParamRange> paramRanges;  // the viewer's slider ranges (repeatable key)
  Vec3 boxMin{-10, -10, -10}, boxMax{10, 10, 10};
  Camera camera;
  std::vector<Light> lights{Light{}};
  Material material;
  MethodParams method;
  Vec3 background{0.08f, 0.09f, 0.12f};
  Vec3 backgroundTop{0.35f, 0.45f, 0.6f};  // vertical gradient from background to this
  int width = 256, height = 256;
  // The part of the width x height image a render produces (empty: all of it). Its rays are
  // the full image's, so windows rendered apart and put together equal the whole render.
  PixelWindow crop;
  // Secondary rays: off for primary-only renders.
  bool shadows = false;
  int reflectionDepth = 0;
  int refractionDepth = 0;
  std::string environment;  // cube-map image folder or file; empty = procedural
};

// The window a render of the scene produces: the crop, or the whole image without one.
inline PixelWindow renderWindow(const Scene& s) {
  return s.crop.empty() ? PixelWindow{0, 0, s.width, s.height} : s.crop;
}

// Whether the window is non-empty and lies inside the width x height image.
inline bool windowFits(const PixelWindow& w, int width, int height) {
  return !w.empty() && w.x >= 0 && w.y >= 0 && w.x <= width - w.width && w.y <= height - w.height;
}

}  // namespace frep
