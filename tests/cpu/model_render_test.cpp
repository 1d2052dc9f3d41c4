// The five benchmark models (assets/models) through the CPU renderer at 64x64 with their
// scene files: a plausible share of hits, finite depths, unit normals, colours in range.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "cpu/cpu_renderer.h"
#include "frep/scene/scene_file.h"
#include "hfc/compile.h"

namespace frep::cpu::test {
namespace {

struct ModelCase {
  const char* name;
  double minHit, maxHit;  // plausible share of hit pixels
};

class BenchmarkModel : public testing::TestWithParam<ModelCase> {};

TEST_P(BenchmarkModel, RendersPlausibleLayers) {
  const ModelCase mc = GetParam();
  const std::string path = std::string(FREP_ASSETS_DIR) + "/models/" + mc.name + ".hf";
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  hfc::CompiledModel m = hfc::compileFile(path);
  std::string diags;
  for (const auto& d : m.diagnostics) diags += hfc::formatDiagnostic(d);
  ASSERT_TRUE(m.ok) << diags;

  Scene s;
  const std::string scenePath = findSceneFor(path);
  if (!scenePath.empty()) s = loadSceneFile(scenePath);
  if (std::string(mc.name) == "metamorphosis" && s.params.empty()) s.params = {0.5};
  s.width = s.height = 64;

  auto r = makeCpuRenderer(m.program, {});
  RenderInfo info;
  Frame f = r->render(s, info);
  ASSERT_EQ(f.pixels(), 64u * 64u);
  long hits = 0;
  for (size_t i = 0; i < f.pixels(); ++i) {
    for (int k = 0; k < 4; ++k) {
      ASSERT_TRUE(f.color[4 * i + k] >= 0.0f && f.color[4 * i + k] <= 1.0f) << "pixel " << i;
    }
    if (f.hit[i] == 0.0f) {
      ASSERT_TRUE(std::isinf(f.depth[i])) << "pixel " << i;
      continue;
    }
    ++hits;
    ASSERT_TRUE(std::isfinite(f.depth[i]) && f.depth[i] > 0.0f) << "pixel " << i;
    const float* n = &f.normal[3 * i];
    ASSERT_TRUE(std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2]));
    ASSERT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0f, 1e-4f) << "pixel " << i;
    ASSERT_GE(f.steps[i], 1.0f);
  }
  const double share = static_cast<double>(hits) / f.pixels();
  EXPECT_GE(share, mc.minHit) << mc.name;
  EXPECT_LE(share, mc.maxHit) << mc.name;
  EXPECT_EQ(info.loopCapHits, 0);
  RecordProperty("hit_share", std::to_string(share));
}

INSTANTIATE_TEST_SUITE_P(Cpu, BenchmarkModel,
                         testing::Values(ModelCase{"cup", 0.05, 0.95},
                                         ModelCase{"shikki", 0.05, 0.95},
                                         ModelCase{"noise_csg", 0.05, 0.95},
                                         ModelCase{"metamorphosis", 0.05, 0.95},
                                         ModelCase{"fractal", 0.05, 0.95}),
                         [](const testing::TestParamInfo<ModelCase>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace frep::cpu::test
