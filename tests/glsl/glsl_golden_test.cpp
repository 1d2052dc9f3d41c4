// Golden tests: the GLSL emitted for hand-built programs and for assets/models/sphere.hf and
// cup.hf is compared with tests/glsl/golden/*.glsl.
// FREP_UPDATE_GOLDEN=1 rewrites the files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hfc/compile.h"
#include "hfc/glsl/glsl_emitter.h"
#include "tests/glsl/test_programs.h"

namespace hfc::glsl {
extern const char* const kPrelude_value;
extern const char* const kPrelude_dual;
extern const char* const kPrelude_interval;
}  // namespace hfc::glsl

namespace {

// The prelude is the same for every model and lives in hfc/glsl/prelude/*.glsl: a golden
// file holds only what the emitter generated for its program, with a marker in its place.
std::string withoutPrelude(std::string code) {
  const std::pair<const char*, const char*> parts[] = {{"value", hfc::glsl::kPrelude_value},
                                                       {"dual", hfc::glsl::kPrelude_dual},
                                                       {"interval", hfc::glsl::kPrelude_interval}};
  for (const auto& [name, text] : parts) {
    std::string t(text);
    while (!t.empty() && t.back() == '\n') t.pop_back();
    size_t at = code.find(t);
    if (at != std::string::npos)
      code.replace(at, t.size(), std::string("// [prelude: hfc/glsl/prelude/") + name + ".glsl]");
  }
  return code;
}

std::string readFile(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void checkGolden(const std::string& name, const std::string& emitted) {
  const std::string code = withoutPrelude(emitted);
  const std::filesystem::path path = std::filesystem::path(FREP_GLSL_GOLDEN_DIR) / (name + ".glsl");
  const char* update = std::getenv("FREP_UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    std::ofstream(path, std::ios::binary) << code;
    return;
  }
  ASSERT_TRUE(std::filesystem::exists(path)) << path << " missing: run with FREP_UPDATE_GOLDEN=1";
  const std::string want = readFile(path);
  if (want == code) return;
  // first differing line, for the message
  std::istringstream a(want), b(code);
  std::string la, lb;
  int line = 1;
  while (std::getline(a, la) && std::getline(b, lb) && la == lb) ++line;
  FAIL() << name << ".glsl differs at line " << line << ":\n  golden: " << la
         << "\n  now:    " << lb << "\n(FREP_UPDATE_GOLDEN=1 regenerates after an intended change)";
}

TEST(GlslGolden, HandBuiltPrograms) {
  for (const glsltest::TestProgram& t : glsltest::allPrograms()) {
    SCOPED_TRACE(t.name);
    checkGolden(t.name, hfc::emitGlsl(t.program).code);
  }
}

TEST(GlslGolden, LineMapCoversEveryLine) {
  for (const glsltest::TestProgram& t : glsltest::allPrograms()) {
    hfc::GlslModel m = hfc::emitGlsl(t.program);
    size_t lines = 0;
    for (char c : m.code) lines += c == '\n';
    EXPECT_EQ(m.lineMap.size(), lines) << t.name;
    int maxLine = 0;
    for (int l : m.lineMap) maxLine = std::max(maxLine, l);
    int maxSrc = 0;
    for (const hfc::Instr& in : t.program.code) maxSrc = std::max(maxSrc, in.loc.line);
    EXPECT_EQ(maxLine, maxSrc) << t.name;
  }
}

TEST(GlslGolden, FormsCanBeLeftOut) {
  hfc::GlslOptions o;
  o.emitGradient = false;
  o.emitInterval = false;
  hfc::GlslModel m = hfc::emitGlsl(glsltest::sphereProgram().program, o);
  EXPECT_NE(m.code.find("float hf_value(vec3 p)"), std::string::npos);
  EXPECT_EQ(m.code.find("hf_gradient"), std::string::npos);
  EXPECT_EQ(m.code.find("hf_interval"), std::string::npos);
}

TEST(GlslGolden, ModelFiles) {
  for (const char* stem : {"sphere", "cup"}) {
    std::filesystem::path path =
        std::filesystem::path(FREP_SOURCE_DIR) / "assets/models" / (std::string(stem) + ".hf");
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    hfc::CompiledModel cm = hfc::compileFile(path.string());
    ASSERT_TRUE(cm.ok) << path;
    cm.program.file = std::string(stem) + ".hf";  // golden text independent of the checkout path
    checkGolden(std::string("model_") + stem, hfc::emitGlsl(cm.program).code);
  }
}

}  // namespace
