// Compiled models on the GPU path, what only it has: a deliberate GLSL-level failure reports
// its .hf line, and EGL and OSMesa give the same image of a benchmark model (the benchmark
// models on every backend are in tests/renderer/model_render_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "gpu/gpu_renderer.h"
#include "hfc/compile.h"
#include "render/scene_file.h"

namespace frep::gpu {
namespace {

std::string modelPath(const std::string& name) {
  return std::string(FREP_MODELS_DIR) + "/" + name + ".hf";
}

TEST(GpuModelError, GlslFailureReportsHfLine) {
  std::string path = modelPath("sphere");
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  hfc::CompiledModel cm = hfc::compileFile(path);
  ASSERT_TRUE(cm.ok);
  GpuOptions o;
  o.context = gpu::ContextKind::Egl;
  int hfLine = 0;
  // Break the first generated line that maps to a .hf line.
  o.glslHook = [&](hfc::GlslModel& m) {
    std::string out;
    size_t pos = 0;
    for (size_t i = 0; i < m.lineMap.size(); ++i) {
      size_t end = m.code.find('\n', pos);
      std::string line = m.code.substr(pos, end - pos);
      if (hfLine == 0 && m.lineMap[i] > 0) {
        hfLine = m.lineMap[i];
        line += " undefined_symbol_q;";
      }
      out += line + "\n";
      pos = end + 1;
    }
    m.code = out;
  };
  try {
    makeGpuRenderer(cm.program, path, o);
    FAIL() << "compiled";
  } catch (const RenderError& e) {
    ASSERT_GT(hfLine, 0);
    std::string want = "sphere.hf:" + std::to_string(hfLine);
    EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
  }
}

TEST(GpuContexts, EglAndOsmesaGiveTheSameImageOfAModel) {
  std::string path = modelPath("cup");
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  hfc::CompiledModel cm = hfc::compileFile(path);
  ASSERT_TRUE(cm.ok);
  Scene s;
  std::string sceneFile = findSceneFor(path);
  if (!sceneFile.empty()) s = loadSceneFile(sceneFile);
  s.width = s.height = 32;
  Frame f[2];
  const char* names[2] = {"egl", "osmesa"};
  for (int k = 0; k < 2; ++k) {
    GpuOptions o;
    o.context = parseContextKind(names[k]);
    RenderInfo info;
    f[k] = makeGpuRenderer(cm.program, path, o)->render(s, info);
    EXPECT_NE(info.device.find(names[k]), std::string::npos) << info.device;
  }
  EXPECT_EQ(f[0].hit, f[1].hit);
  for (size_t i = 0; i < f[0].color.size(); ++i)
    ASSERT_NEAR(f[0].color[i], f[1].color[i], 1e-5f) << i;
}

}  // namespace
}  // namespace frep::gpu
