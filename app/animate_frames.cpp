// Frame scenes, frame file names and the resume test of `frep animate`.
#include "app/animate_frames.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "image/image_io.h"
#include "render/camera.h"

namespace frep {

double varyValue(const AnimationPlan& p, int i) {
  if (p.count <= 1) return p.lo;
  return p.lo + (p.hi - p.lo) * static_cast<double>(i) / static_cast<double>(p.count - 1);
}

namespace {

// The camera as eye, target and up, with the automatic framing resolved.
Camera explicitCamera(const Scene& s) {
  Camera c = s.camera;
  if (!c.autoFrame) return c;
  CameraFrame f = cameraFrame(s);
  c.eye = f.eye;
  c.target = (s.boxMin + s.boxMax) * 0.5f;
  c.up = f.up;
  c.autoFrame = false;
  return c;
}

// v turned by `radians` about the unit axis (Rodrigues' formula, in double).
Vec3 rotate(Vec3 v, Vec3 axis, double radians) {
  const DVec3 a = glm::normalize(DVec3(axis)), w(v);
  const double c = std::cos(radians), s = std::sin(radians);
  return Vec3(w * c + glm::cross(a, w) * s + a * glm::dot(a, w) * (1 - c));
}

}  // namespace

Scene frameScene(const AnimationPlan& p, int i) {
  Scene s = p.base;
  if (static_cast<int>(s.params.size()) < p.varyIndex) s.params.resize(p.varyIndex, 0.0);
  s.params[p.varyIndex - 1] = varyValue(p, i);
  if (p.orbitDeg != 0 && i != 0) {
    Camera c = explicitCamera(s);
    const double angle = p.orbitDeg * i / p.count * 3.14159265358979323846 / 180.0;
    c.eye = c.target + rotate(c.eye - c.target, c.up, angle);
    s.camera = c;
  }
  return s;
}

namespace {

int digits(int count) {
  int d = 4;
  for (long n = 10000; n < count; n *= 10) ++d;
  return d;
}

}  // namespace

std::string framePattern(const AnimationPlan& p) {
  return "frame_%0" + std::to_string(digits(p.count)) + "d" + p.extension;
}

std::string framePath(const AnimationPlan& p, int i) {
  char name[64];
  std::snprintf(name, sizeof name, framePattern(p).c_str(), i);
  return (std::filesystem::path(p.dir) / name).string();
}

bool frameComplete(const std::string& path, int width, int height) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  try {
    if (std::filesystem::path(path).extension() == ".exr") {
      Frame f = readExr(path);
      return f.width == width && f.height == height;
    }
    Image im = readImage(path);
    return im.width == width && im.height == height &&
           im.pixels.size() == static_cast<size_t>(width) * height * im.channels;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace frep
