// GPU against CPU with secondary rays on the five benchmark models at 128x128, in the GPU(S)
// configuration (shadows, one reflection and one refraction bounce, then a refraction depth of
// 3) with a material that both reflects and refracts: frep validate's thresholds on the hit
// mask, depth and normals, and a looser colour bound (reflected and refracted pixels follow
// secondary hits whose small float differences can flip what they show). At 128x128 every
// model covers 2700 pixels or more, so the 0.1% of depths allowed past their bound is a few
// pixels, not none; the time goes into compiling the model's shaders, not into the pixels.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "app/compare.h"
#include "cpu/cpu_renderer.h"
#include "hfc/compile.h"
#include "render/scene_file.h"
#include "tests/renderer/backend.h"

namespace frep {
namespace {

class GpuVsCpuSecondary : public testing::TestWithParam<const char*> {};

TEST_P(GpuVsCpuSecondary, Agree) {
  std::string name = GetParam();
  std::string path = std::string(FREP_ASSETS_DIR) + "/models/" + name + ".hf";
  test::skipUnlessAvailable(test::backendNamed("gpu"));
  if (IsSkipped()) return;
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  hfc::CompiledModel cm = hfc::compileFile(path);
  ASSERT_TRUE(cm.ok);
  Scene s;
  std::string sceneFile = findSceneFor(path);
  if (!sceneFile.empty()) s = loadSceneFile(sceneFile);
  if (name == "metamorphosis" && s.params.empty()) s.params = {0.5};
  s.modelPath = path;
  s.width = s.height = 128;
  auto cpu = makeCpuRenderer(cm.program, CpuOptions{});
  RenderInfo info;
  Frame plain = cpu->render(s, info);
  s.shadows = true;
  s.reflectionDepth = 1;
  s.refractionDepth = 1;
  s.material.reflectivity = 0.3f;
  s.material.transparency = 0.3f;
  Frame c = cpu->render(s, info);
  ASSERT_TRUE(c.color != plain.color) << "the secondary rays change nothing";
  auto gpu = test::backendNamed("gpu").make(cm.program, path);
  // the paper's depth, then a refraction chain of three passes
  for (int depth : {1, 3}) {
    s.refractionDepth = depth;
    if (depth > 1) c = cpu->render(s, info);
    Frame g = gpu->render(s, info);
    CompareThresholds t;
    t.maxColor = 0.1;
    t.colorFrac = 0.97;
    CompareResult r = compareFrames(g, c, t);
    // The size is chosen so that the share of depths allowed past their bound is pixels, not none.
    EXPECT_GE((1 - t.depthFrac) * r.bothHit, 2.0) << r.bothHit << " pixels hit in both";
    std::printf("[%s] GPU vs CPU with secondary rays 128x128, refraction depth %d:\n%s",
                name.c_str(), depth, formatReport(r, t).c_str());
    EXPECT_TRUE(r.maskOk) << r.maskDiff << " mask disagreements";
    EXPECT_TRUE(r.depthOk) << r.depthOver << " pixels over the depth bound";
    EXPECT_TRUE(r.normalOk) << r.normalOver << " pixels over the normal bound";
    EXPECT_TRUE(r.colorOk) << r.colorOver << " pixels over the colour bound (worst "
                           << r.color.value << ", refraction depth " << depth << ")";
  }
}

INSTANTIATE_TEST_SUITE_P(Models, GpuVsCpuSecondary,
                         testing::Values("cup", "metamorphosis", "fractal", "noise_csg", "shikki"),
                         [](const testing::TestParamInfo<const char*>& i) {
                           return std::string(i.param);
                         });

}  // namespace
}  // namespace frep
