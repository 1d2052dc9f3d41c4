// The benchmark models through the whole GPU path (hfc::compileFile -> hfc::emitGlsl -> passes)
// at 64x64: a plausible share of hit pixels, finite values everywhere, unit normals; and a
// compiled model with a deliberate GLSL-level failure reports its .hf line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "frep/scene/scene_file.h"
#include "gpu/gpu_renderer.h"
#include "hfc/compile.h"

namespace frep::gpu {
namespace {

std::string modelPath(const std::string& name) { return std::string(FREP_MODELS_DIR) + "/" + name + ".hf"; }

Scene sceneFor(const std::string& path) {
  Scene s;
  std::string sceneFile = findSceneFor(path);
  if (!sceneFile.empty()) s = loadSceneFile(sceneFile);
  s.modelPath = path;
  s.width = s.height = 64;
  return s;
}

class GpuModel : public ::testing::TestWithParam<const char*> {};

TEST_P(GpuModel, RendersPlausibly) {
  std::string path = modelPath(GetParam());
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not written yet";
  hfc::CompiledModel cm = hfc::compileFile(path);
  ASSERT_TRUE(cm.ok) << (cm.diagnostics.empty() ? "" : hfc::formatDiagnostic(cm.diagnostics[0]));
  GpuOptions o;
  o.context = gpu::ContextKind::Egl;
  auto r = makeGpuRenderer(cm.program, path, o);
  Scene s = sceneFor(path);
  RenderInfo info;
  Frame f = r->render(s, info);
  size_t hits = 0;
  for (size_t i = 0; i < f.pixels(); ++i) {
    for (int k = 0; k < 4; ++k) {
      float c = f.color[4 * i + k];
      ASSERT_TRUE(std::isfinite(c) && c >= 0.0f && c <= 1.0f) << "colour at " << i;
    }
    ASSERT_TRUE(std::isfinite(f.steps[i]));
    if (f.hit[i] != 1.0f) {
      ASSERT_TRUE(std::isinf(f.depth[i]));
      continue;
    }
    ++hits;
    ASSERT_TRUE(std::isfinite(f.depth[i])) << i;
    float n2 = 0;
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(std::isfinite(f.normal[3 * i + k])) << "normal at " << i;
      n2 += f.normal[3 * i + k] * f.normal[3 * i + k];
    }
    EXPECT_NEAR(n2, 1.0f, 1e-3f) << "pixel " << i;
  }
  double share = double(hits) / f.pixels();
  EXPECT_GT(share, 0.02) << GetParam();
  EXPECT_LT(share, 0.98) << GetParam();
  RecordProperty("hit_share", std::to_string(share));
}

INSTANTIATE_TEST_SUITE_P(Benchmark, GpuModel,
                         ::testing::Values("cup", "shikki", "noise_csg", "metamorphosis", "fractal",
                                           "sphere"),
                         [](const ::testing::TestParamInfo<const char*>& p) { return std::string(p.param); });

TEST(GpuModelError, GlslFailureReportsHfLine) {
  std::string path = modelPath("sphere");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not written yet";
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

}  // namespace
}  // namespace frep::gpu

namespace frep::gpu {
namespace {

// The interval and analytic first-hit passes (root_interval.glsl, root_analytic.glsl) agree
// with the approximate one where they both hit.
void expectMethodsAgree(const std::string& name, Method method, const std::string& expectUsed) {
  std::string path = modelPath(name);
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not written yet";
  hfc::CompiledModel cm = hfc::compileFile(path);
  ASSERT_TRUE(cm.ok);
  GpuOptions o;
  o.context = gpu::ContextKind::Egl;
  auto r = makeGpuRenderer(cm.program, path, o);
  Scene s = sceneFor(path);
  s.width = s.height = 48;
  s.method.method = Method::Approx;
  RenderInfo info;
  Frame a = r->render(s, info);
  s.method.method = method;
  Frame b = r->render(s, info);
  EXPECT_EQ(info.methodUsed, expectUsed) << info.methodReason;
  // The sign search may step over thin features the exact methods find: allow a few pixels.
  size_t same = 0, both = 0, close = 0;
  for (size_t i = 0; i < a.pixels(); ++i) {
    same += a.hit[i] == b.hit[i];
    if (a.hit[i] == 1.0f && b.hit[i] == 1.0f) {
      ++both;
      close += std::fabs(a.depth[i] - b.depth[i]) < 2e-2f;
    }
  }
  EXPECT_GT(double(same) / a.pixels(), 0.98) << name;
  EXPECT_GT(double(close) / both, 0.98) << name;
  EXPECT_GT(both, a.pixels() / 50) << name;
}

TEST(GpuMethods, IntervalMatchesApproxOnSphere) { expectMethodsAgree("sphere", Method::Interval, "interval"); }
TEST(GpuMethods, AnalyticMatchesApproxOnSphere) { expectMethodsAgree("sphere", Method::Analytic, "analytic"); }
TEST(GpuMethods, AutoPicksAnalyticForCup) { expectMethodsAgree("cup", Method::Auto, "analytic"); }
TEST(GpuMethods, IntervalOnNoiseCsg) { expectMethodsAgree("noise_csg", Method::Interval, "interval"); }

TEST(GpuMethods, AnalyticRefusedForNoise) {
  std::string path = modelPath("noise_csg");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not written yet";
  hfc::CompiledModel cm = hfc::compileFile(path);
  ASSERT_TRUE(cm.ok);
  GpuOptions o;
  o.context = gpu::ContextKind::Egl;
  auto r = makeGpuRenderer(cm.program, path, o);
  Scene s = sceneFor(path);
  s.width = s.height = 8;
  s.method.method = Method::Analytic;
  RenderInfo info;
  try {
    r->render(s, info);
    FAIL() << "rendered";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("analytic"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace frep::gpu

namespace frep::gpu {
namespace {

TEST(GpuContexts, EglAndOsmesaGiveTheSameImageOfAModel) {
  std::string path = modelPath("cup");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not written yet";
  hfc::CompiledModel cm = hfc::compileFile(path);
  ASSERT_TRUE(cm.ok);
  Scene s = sceneFor(path);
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
  for (size_t i = 0; i < f[0].color.size(); ++i) ASSERT_NEAR(f[0].color[i], f[1].color[i], 1e-5f) << i;
}

}  // namespace
}  // namespace frep::gpu
