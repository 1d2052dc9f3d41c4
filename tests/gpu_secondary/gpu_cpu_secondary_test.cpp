// GPU against CPU with secondary rays on the five benchmark models at 48x48, in the
// GPU(S) configuration (shadows, one reflection and one refraction bounce, then a refraction
// depth of 3) with a material that both reflects and refracts: frep validate's thresholds on the hit mask, depth and normals, and a
// looser colour bound (reflected and refracted pixels follow secondary hits whose small float
// differences can flip what they show). Skipped while the CPU renderer ignores secondary rays.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "cpu/cpu_renderer.h"
#include "frep/app/compare.h"
#include "frep/scene/scene_file.h"
#include "gpu/gpu_renderer.h"
#include "hfc/compile.h"

namespace frep {
namespace {

class GpuVsCpuSecondary : public testing::TestWithParam<const char*> {};

TEST_P(GpuVsCpuSecondary, Agree) {
  std::string name = GetParam();
  std::string path = std::string(FREP_ASSETS_DIR) + "/models/" + name + ".hf";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not written yet";
  hfc::CompiledModel cm = hfc::compileFile(path);
  ASSERT_TRUE(cm.ok);
  Scene s;
  std::string sceneFile = findSceneFor(path);
  if (!sceneFile.empty()) s = loadSceneFile(sceneFile);
  if (name == "metamorphosis" && s.params.empty()) s.params = {0.5};
  s.modelPath = path;
  s.width = s.height = 48;
  auto cpu = makeCpuRenderer(cm.program, CpuOptions{});
  RenderInfo info;
  Frame plain = cpu->render(s, info);
  s.shadows = true;
  s.reflectionDepth = 1;
  s.refractionDepth = 1;
  s.material.reflectivity = 0.3f;
  s.material.transparency = 0.3f;
  Frame c = cpu->render(s, info);
  if (c.color == plain.color) GTEST_SKIP() << "the CPU renderer does not trace secondary rays yet";
  GpuOptions go;
  go.context = gpu::ContextKind::Egl;
  auto gpu = makeGpuRenderer(cm.program, path, go);
  // the paper's depth, then a refraction chain of three passes
  for (int depth : {1, 3}) {
    s.refractionDepth = depth;
    if (depth > 1) c = cpu->render(s, info);
    Frame g = gpu->render(s, info);
    CompareThresholds t;
    t.maxColor = 0.1;
    t.colorFrac = 0.97;
    CompareResult r = compareFrames(g, c, t);
    std::printf("[%s] GPU vs CPU with secondary rays 48x48, refraction depth %d:\n%s", name.c_str(),
                depth, formatReport(r, t).c_str());
    EXPECT_TRUE(r.maskOk) << r.maskDiff << " mask disagreements";
    EXPECT_TRUE(r.depthOk) << r.depthOver << " pixels over the depth bound";
    EXPECT_TRUE(r.normalOk) << r.normalOver << " pixels over the normal bound";
    EXPECT_TRUE(r.colorOk) << r.colorOver << " pixels over the colour bound (worst "
                           << r.color.value << ", refraction depth " << depth << ")";
  }
}

INSTANTIATE_TEST_SUITE_P(Models, GpuVsCpuSecondary,
                         testing::Values("cup", "metamorphosis", "fractal", "noise_csg", "shikki"),
                         [](const testing::TestParamInfo<const char*>& i) { return std::string(i.param); });

}  // namespace
}  // namespace frep
