// The sign grid changes how much the CPU sign search evaluates, never what it finds: each
// benchmark model rendered with the grid off, with the grid's Embree proxy (packets) and with
// the grid's own walk gives the same hits, depths, normals and colours, for primary rays and
// with shadows, reflection and refraction (exit searches included).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "cpu/cpu_renderer.h"
#include "hfc/compile.h"
#include "render/scene_file.h"

namespace frep::cpu::test {
namespace {

class SignGridRender : public testing::TestWithParam<const char*> {};

Frame renderWith(const hfc::Program& p, Scene s, int grid, bool walk) {
  s.method.signGrid = grid;
  if (walk) setenv("FREP_NO_PROXY", "1", 1);
  auto r = makeCpuRenderer(p, {});
  RenderInfo info;
  Frame f = r->render(s, info);
  unsetenv("FREP_NO_PROXY");
  return f;
}

void expectSame(const Frame& a, const Frame& b, const std::string& what) {
  ASSERT_EQ(a.pixels(), b.pixels());
  long hits = 0, mismatches = 0;
  for (size_t i = 0; i < a.pixels(); ++i) {
    hits += a.hit[i] != 0.0f;
    bool same = a.hit[i] == b.hit[i] && (a.hit[i] == 0.0f || a.depth[i] == b.depth[i]);
    for (int k = 0; k < 3; ++k) same = same && a.normal[3 * i + k] == b.normal[3 * i + k];
    for (int k = 0; k < 4; ++k)
      same = same && std::fabs(a.color[4 * i + k] - b.color[4 * i + k]) <= 1e-6f;
    if (!same && ++mismatches <= 3)
      ADD_FAILURE() << what << ": pixel " << i << " depth " << a.depth[i] << " vs " << b.depth[i]
                    << ", hit " << a.hit[i] << " vs " << b.hit[i] << ", steps " << a.steps[i]
                    << " vs " << b.steps[i];
  }
  EXPECT_EQ(mismatches, 0) << what;
  EXPECT_GT(hits, static_cast<long>(a.pixels() / 50)) << what << ": too few hits to mean anything";
}

TEST_P(SignGridRender, SameImageWithAndWithoutTheGrid) {
  const std::string name = GetParam();
  const std::string path = std::string(FREP_ASSETS_DIR) + "/models/" + name + ".hf";
  hfc::CompiledModel m = hfc::compileFile(path);
  ASSERT_TRUE(m.ok) << path;
  Scene s = loadSceneFile(std::string(FREP_ASSETS_DIR) + "/scenes/" + name + ".scene");
  s.width = s.height = 80;
  s.method.method = Method::Approx;
  // Tape pruning rides on the grid and has its own tolerance (tests/methods/prune_render_test):
  // here the grid alone must change nothing.
  s.method.prune = false;
  for (bool secondary : {false, true}) {
    if (secondary) {
      s.shadows = true;
      s.reflectionDepth = s.refractionDepth = 1;
      s.material.reflectivity = s.material.transparency = 0.25f;
    }
    const std::string mode = name + (secondary ? " (secondary rays)" : " (primary rays)");
    const Frame off = renderWith(m.program, s, 0, false);
    expectSame(off, renderWith(m.program, s, 48, false), mode + ", grid proxy");
    expectSame(off, renderWith(m.program, s, 48, true), mode + ", grid walk");
  }
}

INSTANTIATE_TEST_SUITE_P(Benchmark, SignGridRender,
                         testing::Values("cup", "metamorphosis", "fractal", "noise_csg", "shikki"));

}  // namespace
}  // namespace frep::cpu::test
