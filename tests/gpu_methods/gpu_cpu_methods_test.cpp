// GPU against CPU per root-search method with frep validate's thresholds
// (app/compare.h defaults): the analytic method on the cup and the torus, the interval
// method on noise_csg and the cup, at 128x128, where the models cover 4000 pixels or more, so
// the 0.1% of depths allowed past their bound are 4 pixels or more, not none.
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

void expectAgree(const std::string& name, Method method, const char* expectUsed) {
  std::string path = std::string(FREP_ASSETS_DIR) + "/models/" + name + ".hf";
  test::skipUnlessAvailable(test::backendNamed("gpu"));
  if (testing::Test::IsSkipped()) return;
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  hfc::CompiledModel cm = hfc::compileFile(path);
  ASSERT_TRUE(cm.ok);
  Scene s;
  std::string sceneFile = findSceneFor(path);
  if (!sceneFile.empty()) s = loadSceneFile(sceneFile);
  s.modelPath = path;
  s.width = s.height = 128;
  s.method.method = method;
  RenderInfo gi, ci;
  Frame g = test::backendNamed("gpu").make(cm.program, path)->render(s, gi);
  Frame c = makeCpuRenderer(cm.program, CpuOptions{})->render(s, ci);
  EXPECT_EQ(gi.methodUsed, expectUsed) << gi.methodReason;
  EXPECT_EQ(ci.methodUsed, expectUsed) << ci.methodReason;
  CompareThresholds t;
  CompareResult r = compareFrames(g, c, t);
  // The size is chosen so that the share of depths allowed past their bound is pixels, not none.
  EXPECT_GE((1 - t.depthFrac) * r.bothHit, 2.0) << r.bothHit << " pixels hit in both";
  std::printf("[%s/%s] GPU vs CPU 128x128:\n%s", name.c_str(), expectUsed,
              formatReport(r, t).c_str());
  EXPECT_TRUE(r.maskOk) << r.maskDiff << " mask disagreements, " << r.maskDiffSilhouette
                        << " on silhouettes";
  EXPECT_TRUE(r.depthOk) << r.depthOver << " pixels over the depth bound (worst " << r.depth.value
                         << ")";
  EXPECT_TRUE(r.normalOk) << r.normalOver << " pixels over the normal bound";
  EXPECT_EQ(r.nonFinite, 0);
}

TEST(GpuVsCpuMethods, AnalyticCup) { expectAgree("cup", Method::Analytic, "analytic"); }
TEST(GpuVsCpuMethods, AnalyticTorus) { expectAgree("torus", Method::Analytic, "analytic"); }
TEST(GpuVsCpuMethods, IntervalNoiseCsg) { expectAgree("noise_csg", Method::Interval, "interval"); }
TEST(GpuVsCpuMethods, IntervalCup) { expectAgree("cup", Method::Interval, "interval"); }

}  // namespace
}  // namespace frep
