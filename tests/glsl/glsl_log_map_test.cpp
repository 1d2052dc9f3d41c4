// mapShaderLog: driver messages (Mesa and NVIDIA formats) are rewritten to .hf lines.
#include <gtest/gtest.h>

#include "hfc/glsl/glsl_emitter.h"
#include "tests/glsl/test_programs.h"

namespace {

// The first line of m.code (1-based) generated from .hf line `hfLine`.
int codeLineOf(const hfc::GlslModel& m, int hfLine) {
  for (size_t i = 0; i < m.lineMap.size(); ++i)
    if (m.lineMap[i] == hfLine) return static_cast<int>(i) + 1;
  return -1;
}

TEST(GlslLogMap, MesaFormat) {
  hfc::GlslModel m = hfc::emitGlsl(glsltest::controlProgram().program);
  int k = codeLineOf(m, 9);
  ASSERT_GT(k, 0);
  const int first = 3;  // the model code starts at line 3 of the shader
  std::string log = "0:" + std::to_string(k + first - 1) + "(12): error: `foo' undeclared\n";
  std::string mapped = hfc::mapShaderLog(m, log, first);
  EXPECT_NE(mapped.find("control.hf:9: error: `foo' undeclared"), std::string::npos) << mapped;
}

TEST(GlslLogMap, NvidiaFormat) {
  hfc::GlslModel m = hfc::emitGlsl(glsltest::csgProgram().program);
  int k = codeLineOf(m, 5);
  ASSERT_GT(k, 0);
  std::string log = "0(" + std::to_string(k) + ") : error C1008: undefined variable \"q\"\r\n";
  std::string mapped = hfc::mapShaderLog(m, log, 1);
  EXPECT_NE(mapped.find("csg.hf:5: error C1008: undefined variable \"q\""), std::string::npos)
      << mapped;
}

TEST(GlslLogMap, LinesOutsideTheModelStay) {
  hfc::GlslModel m = hfc::emitGlsl(glsltest::sphereProgram().program);
  int past = static_cast<int>(m.lineMap.size()) + 10;
  std::string log = "0:" + std::to_string(past) + "(1): error: in the pass\nsome other text\n";
  std::string mapped = hfc::mapShaderLog(m, log, 1);
  EXPECT_EQ(mapped, log);
}

TEST(GlslLogMap, PreludeLinesNameTheGeneratedCode) {
  hfc::GlslModel m = hfc::emitGlsl(glsltest::sphereProgram().program);
  int k = codeLineOf(m, 0);  // header/prelude
  ASSERT_GT(k, 0);
  std::string mapped = hfc::mapShaderLog(m, "0:" + std::to_string(k) + "(1): warning: w\n", 1);
  EXPECT_NE(mapped.find("sphere.hf: warning: w"), std::string::npos) << mapped;
  EXPECT_NE(mapped.find("generated code"), std::string::npos) << mapped;
}

}  // namespace
