// Scene-file parser: one table of keys, each with a setter that validates its value.
#include "render/scene_file.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <vector>

#include "render/camera.h"

namespace frep {
namespace {

using Bad = std::invalid_argument;
namespace fs = std::filesystem;

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

// Splits on blanks and commas.
std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ' ' || c == '\t' || c == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

double number(const std::string& w) {
  double v = 0;
  const char* b = w.data();
  const char* e = b + w.size();
  if (!w.empty() && *b == '+') ++b;
  auto r = std::from_chars(b, e, v);
  if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v))
    throw Bad("'" + w + "' is not a finite number");
  return v;
}

int integer(const std::string& v, int lo, int hi) {
  std::vector<std::string> w = words(v);
  if (w.size() != 1) throw Bad("expected one integer, got '" + v + "'");
  int n = 0;
  auto r = std::from_chars(w[0].data(), w[0].data() + w[0].size(), n);
  if (r.ec != std::errc() || r.ptr != w[0].data() + w[0].size())
    throw Bad("'" + w[0] + "' is not an integer");
  if (n < lo || n > hi)
    throw Bad("value " + w[0] + " is out of range [" + std::to_string(lo) + ", " +
              std::to_string(hi) + "]");
  return n;
}

std::vector<double> numbers(const std::string& v) {
  std::vector<double> out;
  for (const std::string& w : words(v)) out.push_back(number(w));
  return out;
}

float real(const std::string& v, double lo, double hi, bool openLo = false) {
  std::vector<double> n = numbers(v);
  if (n.size() != 1) throw Bad("expected one number, got '" + v + "'");
  if (n[0] > hi || n[0] < lo || (openLo && n[0] == lo)) {
    std::ostringstream m;
    m << "value " << n[0] << " is out of range " << (openLo ? "(" : "[") << lo << ", " << hi << "]";
    throw Bad(m.str());
  }
  return static_cast<float>(n[0]);
}

Vec3 vec3(const std::vector<double>& n, size_t at) {
  return {static_cast<float>(n[at]), static_cast<float>(n[at + 1]), static_cast<float>(n[at + 2])};
}

Vec3 vec3(const std::string& v) {
  std::vector<double> n = numbers(v);
  if (n.size() != 3) throw Bad("expected 3 numbers (x y z), got '" + v + "'");
  return vec3(n, 0);
}

// A point of the scene (eye, target, box corner, light): each coordinate within
// kMaxSceneCoordinate, beyond which the renderers' single-precision rays are not valid.
void checkCoordinates(const std::vector<double>& n, size_t at) {
  for (size_t i = at; i < at + 3; ++i)
    if (!(std::fabs(n[i]) <= kMaxSceneCoordinate)) {
      std::ostringstream m;
      m << "coordinate " << n[i] << " is out of range [" << -kMaxSceneCoordinate << ", "
        << kMaxSceneCoordinate << "] (the renderers trace single-precision rays)";
      throw Bad(m.str());
    }
}

Vec3 position(const std::string& v) {
  std::vector<double> n = numbers(v);
  if (n.size() != 3) throw Bad("expected 3 numbers (x y z), got '" + v + "'");
  checkCoordinates(n, 0);
  return vec3(n, 0);
}

Vec3 colour(const std::vector<double>& n, size_t at, double hi) {
  for (size_t i = at; i < at + 3; ++i)
    if (n[i] < 0 || n[i] > hi) {
      std::ostringstream m;
      m << "colour component " << n[i] << " is out of range [0, " << hi << "]";
      throw Bad(m.str());
    }
  return vec3(n, at);
}

Vec3 colour(const std::string& v, double hi = 1.0) {
  std::vector<double> n = numbers(v);
  if (n.size() != 3) throw Bad("expected a colour (r g b), got '" + v + "'");
  return colour(n, 0, hi);
}

bool flag(const std::string& v) {
  if (v.empty() || v == "on" || v == "true" || v == "yes" || v == "1") return true;
  if (v == "off" || v == "false" || v == "no" || v == "0") return false;
  throw Bad("expected on|off, got '" + v + "'");
}

void needValue(const std::string& v) {
  if (v.empty()) throw Bad("missing value");
}

using Setter = std::function<void(Scene&, const std::string&, const std::string&)>;

const std::map<std::string, Setter>& setters() {
  static const std::map<std::string, Setter> table = {
      {"camera.eye",
       [](Scene& s, auto& v, auto&) { s.camera.eye = position(v), s.camera.autoFrame = false; }},
      {"camera.target",
       [](Scene& s, auto& v, auto&) { s.camera.target = position(v), s.camera.autoFrame = false; }},
      {"camera.up", [](Scene& s, auto& v, auto&) { s.camera.up = vec3(v); }},
      {"camera.fov", [](Scene& s, auto& v, auto&) { s.camera.fovDeg = real(v, 0, 179, true); }},
      {"camera",
       [](Scene& s, auto& v, auto&) {
         if (v != "auto") throw Bad("expected 'auto', got '" + v + "'");
         s.camera.autoFrame = true;
       }},
      {"light",
       [](Scene& s, auto& v, auto&) {
         std::vector<double> n = numbers(v);
         if (n.size() != 3 && n.size() != 6) throw Bad("expected x y z [r g b], got '" + v + "'");
         Light l;
         checkCoordinates(n, 0);
         l.position = vec3(n, 0);
         if (n.size() == 6) l.color = colour(n, 3, 100.0);
         s.lights.push_back(l);
       }},
      {"box.min", [](Scene& s, auto& v, auto&) { s.boxMin = position(v); }},
      {"box.max", [](Scene& s, auto& v, auto&) { s.boxMax = position(v); }},
      {"material.color", [](Scene& s, auto& v, auto&) { s.material.color = colour(v); }},
      {"material.ambient", [](Scene& s, auto& v, auto&) { s.material.ambient = real(v, 0, 1); }},
      {"material.diffuse", [](Scene& s, auto& v, auto&) { s.material.diffuse = real(v, 0, 1); }},
      {"material.specular", [](Scene& s, auto& v, auto&) { s.material.specular = real(v, 0, 1); }},
      {"material.shininess",
       [](Scene& s, auto& v, auto&) { s.material.shininess = real(v, 0, 10000); }},
      {"material.reflectivity",
       [](Scene& s, auto& v, auto&) { s.material.reflectivity = real(v, 0, 1); }},
      {"material.transparency",
       [](Scene& s, auto& v, auto&) { s.material.transparency = real(v, 0, 1); }},
      {"material.ior", [](Scene& s, auto& v, auto&) { s.material.ior = real(v, 1e-3, 10); }},
      {"method", [](Scene& s, auto& v, auto&) { s.method.method = parseMethodName(v); }},
      {"method.step", [](Scene& s, auto& v, auto&) { s.method.step = real(v, 0, 1e6, true); }},
      {"method.tolerance",
       [](Scene& s, auto& v, auto&) { s.method.tolerance = real(v, 0, 1e6, true); }},
      {"method.max_steps",
       [](Scene& s, auto& v, auto&) { s.method.maxSteps = integer(v, 1, 100000000); }},
      {"method.grid", [](Scene& s, auto& v, auto&) { s.method.signGrid = integer(v, 0, 1024); }},
      {"method.prune", [](Scene& s, auto& v, auto&) { s.method.prune = flag(v); }},
      {"method.interval_stack",
       [](Scene& s, auto& v, auto&) { s.method.intervalStack = integer(v, 1, 1024); }},
      {"normals",
       [](Scene& s, auto& v, auto&) {
         if (v == "gradient")
           s.method.normals = NormalMode::Gradient;
         else if (v == "central")
           s.method.normals = NormalMode::CentralDifference;
         else
           throw Bad("expected gradient|central, got '" + v + "'");
       }},
      {"size", [](Scene& s, auto& v, auto&) { parseSize(v, s.width, s.height); }},
      {"param",
       [](Scene& s, auto& v, auto&) {
         // Items are separated by commas or blanks; an empty item between two commas
         // ("1,,2") is a mistake, not a value to drop.
         std::string t = trim(v);
         if (!t.empty() && (t.front() == ',' || t.back() == ','))
           throw Bad("empty item in '" + v + "'");
         for (size_t c = t.find(','); c != std::string::npos; c = t.find(',', c + 1))
           if (trim(t.substr(c + 1, t.find(',', c + 1) - c - 1)).empty())
             throw Bad("empty item in '" + v + "'");
         s.params = numbers(v);
       }},
      {"param.range",
       [](Scene& s, auto& v, auto&) {
         std::vector<double> n = numbers(v);
         if (n.size() != 3 || n[0] != std::floor(n[0]) || n[0] < 1 || n[0] > 1024)
           throw Bad("expected k lo hi (k a parameter index from 1), got '" + v + "'");
         if (!(n[1] < n[2])) throw Bad("the range's lo must be below its hi");
         const int k = static_cast<int>(n[0]);
         std::erase_if(s.paramRanges, [k](const ParamRange& r) { return r.index == k; });
         s.paramRanges.push_back({k, n[1], n[2]});
       }},
      {"shadows", [](Scene& s, auto& v, auto&) { s.shadows = flag(v); }},
      {"reflection_depth", [](Scene& s, auto& v, auto&) { s.reflectionDepth = integer(v, 0, 16); }},
      {"refraction_depth", [](Scene& s, auto& v, auto&) { s.refractionDepth = integer(v, 0, 16); }},
      {"environment",
       [](Scene& s, auto& v, auto& dir) {
         fs::path p(v);
         if (p.is_relative() && !dir.empty()) p = fs::path(dir) / p;
         s.environment = p.lexically_normal().string();
       }},
      {"background",
       [](Scene& s, auto& v, auto&) {
         std::vector<double> n = numbers(v);
         if (n.size() != 3 && n.size() != 6)
           throw Bad("expected r g b [r g b] (bottom, top), got '" + v + "'");
         s.background = colour(n, 0, 1.0);
         s.backgroundTop = n.size() == 6 ? colour(n, 3, 1.0) : s.background;
       }},
  };
  return table;
}

}  // namespace

Method parseMethodName(const std::string& s) {
  Method m = Method::Approx;
  if (!hfc::parseRayMethod(s, m))
    throw Bad("unknown method '" + s + "' (expected approx|analytic|interval|auto)");
  return m;
}

void parseSize(const std::string& s, int& width, int& height) {
  size_t x = s.find('x');
  if (x == std::string::npos) throw Bad("expected a size WxH (e.g. 256x256), got '" + s + "'");
  width = integer(s.substr(0, x), 1, 16384);
  height = integer(s.substr(x + 1), 1, 16384);
}

void applySceneSetting(Scene& scene, const std::string& key, const std::string& value,
                       const std::string& baseDir) {
  auto it = setters().find(key);
  if (it == setters().end()) throw Bad("unknown key '" + key + "'");
  if (key != "shadows") needValue(value);
  it->second(scene, value, baseDir);
}

void checkScene(const Scene& s) {
  auto within = [](const char* what, Vec3 p) {
    std::vector<double> n{p[0], p[1], p[2]};
    try {
      checkCoordinates(n, 0);
    } catch (const Bad& e) {
      throw Bad(std::string(what) + ": " + e.what());
    }
  };
  within("box.min", s.boxMin);
  within("box.max", s.boxMax);
  for (const Light& l : s.lights) within("light", l.position);
  if (!s.camera.autoFrame) {
    within("camera.eye", s.camera.eye);
    within("camera.target", s.camera.target);
  }
  for (int k = 0; k < 3; ++k)
    if (!(s.boxMin[k] < s.boxMax[k])) throw Bad("box.min must be below box.max on every axis");
  if (!s.camera.autoFrame) {
    Vec3 f = s.camera.target - s.camera.eye;
    if (glm::dot(f, f) == 0) throw Bad("camera.eye and camera.target coincide");
    Vec3 c = glm::cross(safeNormalize(f), safeNormalize(s.camera.up));
    if (glm::dot(c, c) < 1e-8f) throw Bad("camera.up is parallel to the view direction");
  }
  // The camera the renderers build (the automatic one stands back by the box's size over
  // the field of view): its eye must stay where rays are valid too.
  CameraFrame f = cameraFrame(s);
  for (int k = 0; k < 3; ++k)
    if (!(std::fabs(f.eye[k]) <= kMaxCameraDistance) || !std::isfinite(f.forward[k]) ||
        !std::isfinite(f.right[k]) || !std::isfinite(f.up[k])) {
      std::ostringstream m;
      m << "the camera ("
        << (s.camera.autoFrame ? "automatic, from the box and camera.fov" : "camera.eye")
        << ") is out of the renderers' range: eye (" << f.eye[0] << ", " << f.eye[1] << ", "
        << f.eye[2] << "), limit " << kMaxCameraDistance << " per coordinate";
      throw Bad(m.str());
    }
}

Scene parseScene(const std::string& text, const std::string& fileName, Scene base) {
  std::istringstream in(text);
  std::string line;
  std::string dir = fs::path(fileName).parent_path().string();
  int lineNo = 0, lastGeometryLine = 0;
  bool lightsCleared = false;  // the first `light` line replaces the default light
  while (std::getline(in, line)) {
    ++lineNo;
    std::string body = trim(line.substr(0, line.find('#')));
    if (body.empty()) continue;
    size_t eq = body.find('=');
    std::string key = trim(body.substr(0, eq));
    std::string value = eq == std::string::npos ? "" : trim(body.substr(eq + 1));
    auto fail = [&](const std::string& msg) {
      throw SceneError(fileName + ":" + std::to_string(lineNo) + ": " + msg);
    };
    if (key.empty()) fail("missing key before '='");
    if (!setters().count(key)) fail("unknown key '" + key + "'");
    if (eq == std::string::npos && key != "shadows") fail("missing '=' after '" + key + "'");
    try {
      if (key == "light" && !lightsCleared) {
        base.lights.clear();
        lightsCleared = true;
      }
      applySceneSetting(base, key, value, dir);
    } catch (const Bad& e) {
      fail(key + ": " + e.what());
    }
    if (key.rfind("box.", 0) == 0 || key.rfind("camera", 0) == 0) lastGeometryLine = lineNo;
  }
  try {
    checkScene(base);
  } catch (const Bad& e) {
    throw SceneError(fileName + ":" + std::to_string(lastGeometryLine ? lastGeometryLine : lineNo) +
                     ": " + e.what());
  }
  return base;
}

namespace {

std::string readSceneText(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw SceneError(path + ": is a directory, not a scene file");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw SceneError(path + ": cannot read scene file");
  // Read in blocks, never past the limit: an endless input (/dev/zero) fails at once.
  std::string text;
  char block[1 << 16];
  while (f) {
    f.read(block, sizeof block);
    text.append(block, static_cast<size_t>(f.gcount()));
    if (text.size() > kMaxSceneFileBytes)
      throw SceneError(path + ": is larger than the limit of " +
                       std::to_string(kMaxSceneFileBytes >> 20) + " MiB for a scene file");
  }
  if (f.bad()) throw SceneError(path + ": cannot read scene file");
  return text;
}

}  // namespace

Scene loadSceneFile(const std::string& path, Scene base) {
  return parseScene(readSceneText(path), path, std::move(base));
}

std::string settingLocation(const std::string& scenePath, const std::string& key) {
  if (scenePath.empty()) return "";
  std::string text;
  try {
    text = readSceneText(scenePath);
  } catch (const SceneError&) {
    return scenePath;
  }
  std::istringstream in(text);
  std::string line;
  int lineNo = 0, found = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    std::string body = trim(line.substr(0, line.find('#')));
    if (trim(body.substr(0, body.find('='))) == key) found = lineNo;
  }
  return found ? scenePath + ":" + std::to_string(found) : scenePath;
}

std::string findSceneFor(const std::string& modelPath) {
  fs::path m(modelPath);
  fs::path stem = m.stem();
  stem += ".scene";
  fs::path dir = m.parent_path();
  for (const fs::path& c : {dir / stem, dir / ".." / "scenes" / stem}) {
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) return c.lexically_normal().string();
  }
  return "";
}

}  // namespace frep
