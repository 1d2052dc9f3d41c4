// mapShaderLog: rewrites driver info logs so that their line references point at the .hf
// model. Understands Mesa ("0:123(4): error: ...") and NVIDIA ("0(123) : error C0000: ...").
#include <regex>
#include <sstream>

#include "hfc/glsl/glsl_emitter.h"

namespace hfc {

namespace {

// The .hf line for full-shader line `glslLine`, or 0 when it is not from the model's code.
int hfLineOf(const GlslModel& m, int glslLine, int firstLine, bool* inCode) {
  int k = glslLine - firstLine;  // 0-based line of m.code
  *inCode = k >= 0 && k < static_cast<int>(m.lineMap.size());
  return *inCode ? m.lineMap[k] : 0;
}

std::string rewrite(const GlslModel& m, int glslLine, int firstLine, const std::string& rest) {
  bool inCode = false;
  int hf = hfLineOf(m, glslLine, firstLine, &inCode);
  const std::string file = m.file.empty() ? std::string("model.hf") : m.file;
  std::string where = " [GLSL line " + std::to_string(glslLine) + "]";
  if (hf > 0) return file + ":" + std::to_string(hf) + ": " + rest + where;
  if (inCode) return file + ": " + rest + where + " (generated code)";
  return "";
}

}  // namespace

std::string mapShaderLog(const GlslModel& m, const std::string& log, int firstLine) {
  static const std::regex kMesa(R"(^\s*\d+:(\d+)\(\d+\):\s*(.*)$)");
  static const std::regex kNvidia(R"(^\s*\d+\((\d+)\)\s*:\s*(.*)$)");
  std::istringstream in(log);
  std::ostringstream out;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::smatch mt;
    std::string mapped;
    if (std::regex_match(line, mt, kMesa) || std::regex_match(line, mt, kNvidia))
      mapped = rewrite(m, std::stoi(mt[1].str()), firstLine, mt[2].str());
    out << (mapped.empty() ? line : mapped) << "\n";
  }
  return out.str();
}

}  // namespace hfc
