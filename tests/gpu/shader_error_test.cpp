// A model whose GLSL fails to compile: the RenderError names the pass and the .hf line.
#include <gtest/gtest.h>

#include "gpu/gpu_renderer.h"
#include "tests/gpu/sphere_glsl.h"

namespace frep::gpu {
namespace {

TEST(GpuShaderError, ReportsTheHfLine) {
  hfc::GlslModel m = test::sphereGlsl();
  m.file = "broken.hf";
  // Break hf_value's return line and say it came from broken.hf:17.
  size_t at = m.code.find("return hf_a[0]");
  int line = 0;
  for (size_t i = 0; i < at; ++i) line += m.code[i] == '\n';
  m.code.replace(at, 6, "return undefined_symbol_q +");
  m.lineMap.assign(m.lineMap.size(), 0);
  m.lineMap[line] = 17;
  GpuOptions o;
  o.context = gpu::ContextKind::Egl;
  try {
    makeGpuRendererFromGlsl(m, o);
    FAIL() << "compiled";
  } catch (const RenderError& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find("broken.hf:17"), std::string::npos) << msg;
    EXPECT_NE(msg.find("first_hit"), std::string::npos) << msg;
    EXPECT_NE(msg.find("undefined_symbol_q"), std::string::npos) << msg;
  }
}

TEST(GpuShaderError, HookInjectsAFailure) {
  GpuOptions o;
  o.context = gpu::ContextKind::Egl;
  o.glslHook = [](hfc::GlslModel& m) {
    m.code += "this is not glsl;\n";
    m.lineMap.push_back(3);
  };
  try {
    makeGpuRendererFromGlsl(test::sphereGlsl(), o);
    FAIL() << "compiled";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("sphere.hf:3"), std::string::npos) << e.what();
  }
}

TEST(GpuShaderError, NoContextIsARenderError) {
  GpuOptions o;
  o.context = static_cast<ContextKind>(-1);  // a kind no context path serves
  EXPECT_THROW(makeGpuRendererFromGlsl(test::sphereGlsl(), o), RenderError);
}

}  // namespace
}  // namespace frep::gpu
