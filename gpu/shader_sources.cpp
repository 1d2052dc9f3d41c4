// Include expansion over the embedded shader files, and the constants prelude.
#include "gpu/shader_sources.h"

#include <cassert>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

#include "render/constants.h"
#include "render/renderer.h"

namespace frep::gpu {

namespace {

void expand(const std::string& requested, const IncludeAliases& aliases,
            std::set<std::string>& seen, std::string& out) {
  auto alias = aliases.find(requested);
  const std::string& name = alias == aliases.end() ? requested : alias->second;
  if (!seen.insert(name).second) return;
  std::string_view text = embeddedShader(name);
  if (text.empty()) throw RenderError("internal: no embedded shader named '" + name + "'");
  std::istringstream in{std::string(text)};
  std::string line;
  while (std::getline(in, line)) {
    size_t p = line.find_first_not_of(" \t");
    if (p != std::string::npos && line.compare(p, 8, "#include") == 0) {
      size_t q0 = line.find('"', p), q1 = line.rfind('"');
      if (q0 == std::string::npos || q1 <= q0)
        throw RenderError("internal: bad #include in " + name + ": " + line);
      expand(line.substr(q0 + 1, q1 - q0 - 1), aliases, seen, out);
      continue;
    }
    out += line;
    out += '\n';
  }
}

// A float literal GLSL reads back as v: 9 significant digits, always with a '.' or an
// exponent (a float, not an int), negatives in parentheses.
std::string glslFloat(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  assert(std::strtof(buf, nullptr) == v);  // 9 digits always read back as the same float
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return v < 0 ? "(" + s + ")" : s;
}

std::string glslVec3(Vec3 v) {
  return "vec3(" + glslFloat(v.x) + ", " + glslFloat(v.y) + ", " + glslFloat(v.z) + ")";
}

}  // namespace

std::string constantsPrelude() {
  std::string out;
  auto define = [&](const char* name, const std::string& value) {
    out += std::string("#define ") + name + " " + value + "\n";
  };
  define("HF_MAX_LIGHTS", std::to_string(kMaxLights));
  define("HF_CENTRAL_H", glslFloat(kCentralStep));
  define("HF_NEWTON_MAX_ITERATIONS", std::to_string(kNewtonMaxIterations));
  define("HF_NEWTON_CONVERGED", glslFloat(kNewtonConverged));
  define("HF_ENV_HORIZON", glslFloat(kEnvHorizon));
  define("HF_ENV_CHECKER_SCALE", glslFloat(kEnvCheckerScale));
  define("HF_ENV_GROUND_FADE", glslFloat(kEnvGroundFade));
  define("HF_ENV_TILE_LIGHT", glslVec3(kEnvTileLight));
  define("HF_ENV_TILE_DARK", glslVec3(kEnvTileDark));
  define("HF_ENV_HAZE", glslVec3(kEnvHaze));
  define("HF_ENV_SKY_LOW", glslVec3(kEnvSkyLow));
  define("HF_ENV_SKY_HIGH", glslVec3(kEnvSkyHigh));
  return out;
}

std::string shaderSource(const std::string& name, const IncludeAliases& aliases) {
  std::set<std::string> seen;
  std::string out;
  expand(name, aliases, seen, out);
  return out;
}

}  // namespace frep::gpu
