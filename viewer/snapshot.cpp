// Writing screenshots and scene files.
#include "viewer/snapshot.h"

#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "image/atomic_file.h"
#include "image/image_io.h"

namespace frep::viewer {

namespace {

std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

// Parameters are doubles (the CPU evaluators read them so): all 17 digits.
std::string numDouble(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string vec(Vec3 v) { return num(v[0]) + " " + num(v[1]) + " " + num(v[2]); }

const std::set<std::string>& keys() {
  static const std::set<std::string> k{"size",
                                       "box.min",
                                       "box.max",
                                       "camera.eye",
                                       "camera.target",
                                       "camera.up",
                                       "camera.fov",
                                       "camera",
                                       "light",
                                       "material.color",
                                       "material.ambient",
                                       "material.diffuse",
                                       "material.specular",
                                       "material.shininess",
                                       "material.reflectivity",
                                       "material.transparency",
                                       "material.ior",
                                       "method",
                                       "method.step",
                                       "method.tolerance",
                                       "method.max_steps",
                                       "method.grid",
                                       "method.interval_stack",
                                       "normals",
                                       "param",
                                       "shadows",
                                       "reflection_depth",
                                       "refraction_depth",
                                       "environment",
                                       "background",
                                       "param.range"};
  return k;
}

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

}  // namespace

std::vector<std::string> writeScreenshot(const Frame& frame, const std::string& path) {
  std::filesystem::path p(path);
  if (p.extension() == ".exr" || p.extension() == ".png") p.replace_extension();
  const std::string exr = p.string() + ".exr", png = p.string() + ".png";
  writeExr(frame, exr);
  writePng(frame, png);
  return {exr, png};
}

bool writtenKey(const std::string& key) { return keys().count(key) > 0; }

std::vector<std::string> unwrittenLines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::string body = trim(line.substr(0, line.find('#')));
    if (body.empty()) continue;
    std::string key = trim(body.substr(0, body.find('=')));
    if (!writtenKey(key)) out.push_back(body);
  }
  return out;
}

std::string sceneText(const Scene& s, const std::vector<std::string>& extraLines) {
  std::ostringstream o;
  o << "# A view saved by frep view (docs/scene_format.md).\n";
  for (const std::string& l : extraLines) o << l << "\n";
  o << "size = " << s.width << "x" << s.height << "\n";
  o << "box.min = " << vec(s.boxMin) << "\nbox.max = " << vec(s.boxMax) << "\n";
  if (s.camera.autoFrame) {
    o << "camera = auto\n";
  } else {
    o << "camera.eye = " << vec(s.camera.eye) << "\ncamera.target = " << vec(s.camera.target)
      << "\ncamera.up = " << vec(s.camera.up) << "\n";
  }
  o << "camera.fov = " << num(s.camera.fovDeg) << "\n";
  for (const Light& l : s.lights) o << "light = " << vec(l.position) << " " << vec(l.color) << "\n";
  const Material& m = s.material;
  o << "material.color = " << vec(m.color) << "\nmaterial.ambient = " << num(m.ambient)
    << "\nmaterial.diffuse = " << num(m.diffuse) << "\nmaterial.specular = " << num(m.specular)
    << "\nmaterial.shininess = " << num(m.shininess)
    << "\nmaterial.reflectivity = " << num(m.reflectivity)
    << "\nmaterial.transparency = " << num(m.transparency) << "\nmaterial.ior = " << num(m.ior)
    << "\n";
  const MethodParams& mp = s.method;
  o << "method = " << methodName(mp.method) << "\nmethod.step = " << num(mp.step)
    << "\nmethod.tolerance = " << num(mp.tolerance) << "\nmethod.max_steps = " << mp.maxSteps
    << "\nmethod.grid = " << mp.signGrid << "\nmethod.interval_stack = " << mp.intervalStack
    << "\nnormals = " << (mp.normals == NormalMode::Gradient ? "gradient" : "central") << "\n";
  if (!s.params.empty()) {
    o << "param =";
    for (double p : s.params) o << " " << numDouble(p);
    o << "\n";
  }
  for (const ParamRange& r : s.paramRanges)
    o << "param.range = " << r.index << " " << numDouble(r.lo) << " " << numDouble(r.hi) << "\n";
  o << "shadows = " << (s.shadows ? "on" : "off") << "\nreflection_depth = " << s.reflectionDepth
    << "\nrefraction_depth = " << s.refractionDepth << "\n";
  if (!s.environment.empty())
    o << "environment = " << std::filesystem::absolute(s.environment).string() << "\n";
  o << "background = " << vec(s.background) << " " << vec(s.backgroundTop) << "\n";
  return o.str();
}

void writeSceneFile(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.writeAll(text.data(), text.size());
  f.commit();
}

}  // namespace frep::viewer
