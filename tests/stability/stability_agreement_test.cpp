// The stability suite (assets/models/stability) at 64x64: on every case, per method, the GPU
// and the CPU agree on the hit mask away from silhouettes and neither frame holds a NaN or an
// inf outside the depth of misses; the default method (auto) has no interior mask error
// against the reference mode. A method that does not apply to a case (analytic on a model that
// is not a CSG tree of polynomials) is refused by both backends.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "app/compare.h"
#include "cpu/cpu_renderer.h"
#include "hfc/compile.h"
#include "render/scene_file.h"
#include "tests/renderer/backend.h"

namespace frep {
namespace {

// The cases whose every render finishes in seconds, every method agreeing on both backends.
// overflow: every method finds the object on both (a float sample with no finite value takes
// the sign of its double value, docs/ray_methods.md "Float overflow").
const char* const kCases[] = {"sphere",
                              "overflow",
                              "thin_shell",
                              "thin_slab",
                              "rfunc_corners",
                              "domain_holes",
                              "multiple_roots",
                              "touching_zero",
                              "near_degenerate_quartic",
                              "discontinuous_step",
                              "runaway_loop",
                              "tiny_feature",
                              "far_origin",
                              "huge_box",
                              "sphere_search"};

// The default method matches the reference on every case of the suite: overflow too (auto
// takes the analytic method there, whose leaves are scaled into float's range), tiny_feature
// and far_origin (the analytic method solves about the model's centre from the ray's nearest
// point).
const char* const kAutoExactCases[] = {"sphere",
                                       "overflow",
                                       "thin_shell",
                                       "thin_slab",
                                       "rfunc_corners",
                                       "domain_holes",
                                       "multiple_roots",
                                       "touching_zero",
                                       "near_degenerate_quartic",
                                       "discontinuous_step",
                                       "runaway_loop",
                                       "tiny_feature",
                                       "far_origin",
                                       "huge_box",
                                       "sphere_search"};

// Cases where a float method is expected to fail against the reference (README.md of the
// suite): only there may a method other than auto have interior mask errors; GPU and CPU
// must agree everywhere.
struct Loaded {
  hfc::Program program;
  Scene scene;
  std::string path;
};

Loaded load(const std::string& name) {
  Loaded l;
  l.path = std::string(FREP_ASSETS_DIR) + "/models/stability/" + name + ".hf";
  hfc::CompiledModel cm = hfc::compileFile(l.path);
  EXPECT_TRUE(cm.ok) << l.path;
  l.program = cm.program;
  l.scene = loadSceneFile(findSceneFor(l.path));
  l.scene.modelPath = l.path;
  l.scene.width = l.scene.height = 64;
  l.scene.method.prune = false;  // per-cell tapes count capped calls, not rays
  return l;
}

// Pixels that are finite where they must be: colour always, normal on hits.
long nonFinitePixels(const Frame& f) {
  long n = 0;
  for (size_t i = 0; i < f.pixels(); ++i) {
    bool bad = false;
    for (int k = 0; k < 4; ++k) bad |= !std::isfinite(f.color[4 * i + k]);
    for (int k = 0; k < 3; ++k) bad |= !std::isfinite(f.normal[3 * i + k]);
    n += bad;
  }
  return n;
}

long interiorMaskErrors(const Frame& a, const Frame& b) {
  CompareResult r = compareFrames(a, b, CompareThresholds{});
  return r.maskDiff - r.maskDiffSilhouette;
}

class Stability : public testing::TestWithParam<const char*> {};
class StabilityAuto : public testing::TestWithParam<const char*> {};

TEST_P(Stability, GpuAndCpuAgreePerMethod) {
  test::skipUnlessAvailable(test::backendNamed("gpu"));
  if (IsSkipped()) return;
  Loaded l = load(GetParam());
  for (Method m : {Method::Approx, Method::Interval, Method::Analytic, Method::Auto}) {
    Scene s = l.scene;
    s.method.method = m;
    RenderInfo gi, ci;
    Frame g, c;
    bool gpuRefused = false, cpuRefused = false;
    try {
      g = test::backendNamed("gpu").make(l.program, l.path)->render(s, gi);
    } catch (const RenderError&) {
      gpuRefused = true;
    }
    try {
      c = makeCpuRenderer(l.program, CpuOptions{})->render(s, ci);
    } catch (const RenderError&) {
      cpuRefused = true;
    }
    const std::string what = std::string(GetParam()) + " " + hfc::rayMethodName(m);
    ASSERT_EQ(gpuRefused, cpuRefused) << what;
    if (gpuRefused) {
      EXPECT_EQ(m, Method::Analytic) << what << ": only analytic may be refused";
      continue;
    }
    EXPECT_EQ(gi.methodUsed, ci.methodUsed) << what;
    EXPECT_EQ(interiorMaskErrors(g, c), 0) << what << ": GPU vs CPU";
    EXPECT_EQ(nonFinitePixels(g), 0) << what << " on the GPU";
    EXPECT_EQ(nonFinitePixels(c), 0) << what << " on the CPU";
    if (ci.methodUsed == "approx") {  // the rays a loop cap ended (docs/ray_methods.md)
      EXPECT_EQ(gi.loopCapHits, ci.loopCapHits) << what << ": rays ended at the loop cap";
    }
  }
}

TEST_P(StabilityAuto, AutoHasNoInteriorMaskErrorAgainstReference) {
  Loaded l = load(GetParam());
  Scene s = l.scene;
  s.method.method = Method::Auto;
  RenderInfo ri, ci;
  CpuOptions ref;
  ref.reference = true;
  Frame r = makeCpuRenderer(l.program, ref)->render(s, ri);
  Frame c = makeCpuRenderer(l.program, CpuOptions{})->render(s, ci);
  EXPECT_EQ(interiorMaskErrors(r, c), 0) << GetParam() << ": CPU auto vs reference";
  EXPECT_EQ(nonFinitePixels(r), 0) << GetParam() << ": reference";
  test::skipUnlessAvailable(test::backendNamed("gpu"));
  if (IsSkipped()) return;
  RenderInfo gi;
  Frame g = test::backendNamed("gpu").make(l.program, l.path)->render(s, gi);
  EXPECT_EQ(interiorMaskErrors(r, g), 0) << GetParam() << ": GPU auto vs reference";
}

// Every model of the suite is a case of the auto-against-reference test.
TEST(StabilitySuite, AutoCoversEveryCase) {
  int models = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(FREP_ASSETS_DIR) + "/models/stability")) {
    if (e.path().extension() != ".hf") continue;
    ++models;
    const std::string name = e.path().stem().string();
    EXPECT_NE(std::find_if(std::begin(kAutoExactCases), std::end(kAutoExactCases),
                           [&](const char* c) { return name == c; }),
              std::end(kAutoExactCases))
        << name;
  }
  EXPECT_EQ(models, static_cast<int>(std::size(kAutoExactCases)));
}

std::string caseName(const testing::TestParamInfo<const char*>& i) { return i.param; }

INSTANTIATE_TEST_SUITE_P(Suite, Stability, testing::ValuesIn(kCases), caseName);
INSTANTIATE_TEST_SUITE_P(Suite, StabilityAuto, testing::ValuesIn(kAutoExactCases), caseName);

}  // namespace
}  // namespace frep
