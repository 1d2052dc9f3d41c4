// GPU (here llvmpipe) against CPU (Embree) on the five benchmark models at 128x128, through
// the layers of frep::Frame (app/compare.h), with frep validate's thresholds: hit-mask
// disagreements at most 0.1% of pixels and only on silhouettes; depth relative error at most
// 1e-4 on 99.9% of the pixels both hit; normals within 1 degree on 99%. Each backend's error
// against the CPU reference mode is reported (not gated) on a small image.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "app/compare.h"
#include "cpu/cpu_renderer.h"
#include "hfc/compile.h"
#include "render/scene_file.h"
#include "tests/renderer/backend.h"

namespace frep::validation {
namespace {

struct Model {
  hfc::Program program;
  std::string path;
  Scene scene;
};

Model loadModel(const std::string& name, int size) {
  Model m;
  m.path = std::string(FREP_ASSETS_DIR) + "/models/" + name + ".hf";
  hfc::CompiledModel cm = hfc::compileFile(m.path);
  std::string diags;
  for (const auto& d : cm.diagnostics) diags += hfc::formatDiagnostic(d);
  EXPECT_TRUE(cm.ok) << diags;
  m.program = cm.program;
  std::string scenePath = findSceneFor(m.path);
  if (!scenePath.empty()) m.scene = loadSceneFile(scenePath);
  if (name == "metamorphosis" && m.scene.params.empty()) m.scene.params = {0.5};
  m.scene.modelPath = m.path;
  m.scene.width = m.scene.height = size;
  return m;
}

Frame renderGpu(const Model& m) {
  RenderInfo info;
  return test::backendNamed("gpu").make(m.program, m.path)->render(m.scene, info);
}

Frame renderCpu(const Model& m, bool reference) {
  CpuOptions o;
  o.reference = reference;
  auto r = makeCpuRenderer(m.program, o);
  RenderInfo info;
  return r->render(m.scene, info);
}

class GpuVsCpu : public testing::TestWithParam<const char*> {};

TEST_P(GpuVsCpu, LayersAgree) {
  Model m = loadModel(GetParam(), 128);
  ASSERT_FALSE(m.program.code.empty());
  test::skipUnlessAvailable(test::backendNamed("gpu"));
  if (IsSkipped()) return;
  Frame gpu = renderGpu(m);
  Frame cpu = renderCpu(m, false);
  CompareThresholds t;  // the defaults are frep validate's thresholds
  CompareResult r = compareFrames(gpu, cpu, t);
  // The size is chosen so that the share of depths allowed past their bound is pixels, not none.
  EXPECT_GE((1 - t.depthFrac) * r.bothHit, 2.0) << r.bothHit << " pixels hit in both";
  std::printf("[%s] GPU vs CPU 128x128:\n%s", GetParam(), formatReport(r, t).c_str());
  EXPECT_TRUE(r.maskOk) << "hit masks: " << r.maskDiff << " disagreements, " << r.maskDiffSilhouette
                        << " on silhouettes";
  EXPECT_TRUE(r.depthOk) << r.depthOver << " pixels over the depth bound";
  EXPECT_TRUE(r.normalOk) << r.normalOver << " pixels over the normal bound";
  EXPECT_EQ(r.nonFinite, 0);
  RecordProperty("mask_diff", std::to_string(r.maskDiff));
  RecordProperty("depth_over", std::to_string(r.depthOver));
  RecordProperty("normal_over", std::to_string(r.normalOver));
  RecordProperty("color_over", std::to_string(r.colorOver));
}

// Reported, not gated: how far each fast path is from the double-precision reference.
TEST_P(GpuVsCpu, AgainstReferenceReported) {
  // Small: the reference is the double-precision point evaluator at step/8 (shikki at 24x24
  // took 34 s here).
  const int size = std::string(GetParam()) == "shikki" ? 10 : 16;
  Model m = loadModel(GetParam(), size);
  ASSERT_FALSE(m.program.code.empty());
  Frame ref = renderCpu(m, true);
  Frame cpu = renderCpu(m, false);
  CompareThresholds t;
  CompareResult rc = compareFrames(cpu, ref, t);
  std::printf("[%s] CPU vs reference %dx%d:\n%s", GetParam(), size, size,
              formatReport(rc, t).c_str());
  RecordProperty("cpu_vs_ref_depth_max", std::to_string(rc.depth.value));
  if (test::backendNamed("gpu").unavailable().empty()) {
    Frame gpu = renderGpu(m);
    CompareResult rg = compareFrames(gpu, ref, t);
    std::printf("[%s] GPU vs reference %dx%d:\n%s", GetParam(), size, size,
                formatReport(rg, t).c_str());
    RecordProperty("gpu_vs_ref_depth_max", std::to_string(rg.depth.value));
  }
  EXPECT_EQ(ref.pixels(), cpu.pixels());
}

INSTANTIATE_TEST_SUITE_P(Models, GpuVsCpu,
                         testing::Values("cup", "metamorphosis", "fractal", "noise_csg", "shikki"),
                         [](const testing::TestParamInfo<const char*>& i) {
                           return std::string(i.param);
                         });

}  // namespace
}  // namespace frep::validation
