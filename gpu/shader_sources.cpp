// Include expansion over the embedded shader files.
#include "gpu/shader_sources.h"

#include <set>
#include <sstream>

#include "frep/scene/renderer.h"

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

}  // namespace

std::string shaderSource(const std::string& name, const IncludeAliases& aliases) {
  std::set<std::string> seen;
  std::string out;
  expand(name, aliases, seen, out);
  return out;
}

}  // namespace frep::gpu
