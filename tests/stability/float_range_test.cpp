// Which models get the double re-evaluation of their non-finite float samples
// (docs/ray_methods.md, "Float overflow"): hfc::mayLeaveFloatRange is true for the stability
// suite's overflow case and false for every other model of assets/models over its scene box,
// so only overflow's GPU chain carries the double value form (HF_DOUBLE_VALUE) and the other
// models' shaders and images stay as they were; the double form of every op family compiles
// and agrees with the CPU's double values on a model past float's range.
#include <gtest/gtest.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <filesystem>
#include <string>

#include "app/compare.h"
#include "cpu/cpu_renderer.h"
#include "gpu/gpu_renderer.h"
#include "hfc/batch/batch_evaluator.h"
#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"
#include "hfc/glsl/glsl_emitter.h"
#include "hfc/methods/double_resample.h"
#include "hfc/methods/float_range.h"
#include "render/scene_file.h"
#include "tests/renderer/backend.h"
#include "tests/stability/hit_pixels.h"

namespace frep {
namespace {

namespace fs = std::filesystem;

bool leavesFloatRange(const hfc::Program& p, const Scene& s) {
  const float lo[3] = {s.boxMin.x, s.boxMin.y, s.boxMin.z};
  const float hi[3] = {s.boxMax.x, s.boxMax.y, s.boxMax.z};
  return hfc::mayLeaveFloatRange(p, lo, hi, s.params);
}

TEST(FloatRange, OnlyOverflowLeavesFloatRange) {
  int models = 0;
  for (const char* dir : {"/models", "/models/stability"}) {
    for (const auto& e : fs::directory_iterator(std::string(FREP_ASSETS_DIR) + dir)) {
      if (e.path().extension() != ".hf") continue;
      const std::string path = e.path().string();
      hfc::CompiledModel cm = hfc::compileFile(path);
      ASSERT_TRUE(cm.ok) << path;
      const std::string scene = findSceneFor(path);
      const Scene s = scene.empty() ? Scene{} : loadSceneFile(scene);
      EXPECT_EQ(leavesFloatRange(cm.program, s), e.path().stem() == "overflow") << path;
      ++models;
    }
  }
  EXPECT_GE(models, 20);
}

hfc::Program compiled(const std::string& src) {
  hfc::CompiledModel cm = hfc::compileSource(src, "range.hf");
  EXPECT_TRUE(cm.ok) << src;
  return cm.program;
}

TEST(FloatRange, ValuesBranchesAndLoops) {
  Scene s;
  s.boxMin = {-1, -1, -1}, s.boxMax = {1, 1, 1};
  EXPECT_FALSE(leavesFloatRange(compiled("m(x[3], a[1]) { m = 1 - x[1]^2 - x[2]^2; }"), s));
  // 1e20^2 = 1e40 past float (3.4e38), though the result is small
  EXPECT_TRUE(leavesFloatRange(
      compiled("m(x[3], a[1]) { y = x[1] * 1e20; m = sqrt(y * y + 1) * 1e-30 - 1; }"), s));
  EXPECT_TRUE(leavesFloatRange(compiled("m(x[3], a[1]) { m = exp(100 * x[1]) - 1; }"), s));
  // an R-function squares its operands: 1e19 is safe alone, not under |
  EXPECT_TRUE(leavesFloatRange(compiled("m(x[3], a[1]) { m = (x[1] * 2e19) | x[2]; }"), s));
  // a store in a branch counts whether or not it is taken
  EXPECT_TRUE(leavesFloatRange(
      compiled("m(x[3], a[1]) { w = 0; if (x[1] > 5) then w = 1e39; endif; m = w - 1; }"), s));
  // a loop whose variables settle is followed; one that keeps growing leaves the range
  EXPECT_FALSE(leavesFloatRange(compiled("m(x[3], a[1]) { i = 0; w = x[1];"
                                         " while (i < 5) loop w = 0.5 * w; i = i + 0; endloop;"
                                         " m = w; }"),
                                s));
  EXPECT_TRUE(leavesFloatRange(compiled("m(x[3], a[1]) { i = 0; w = 1 + x[1];"
                                        " while (i < 500) loop w = w * w + 1; i = i + 1;"
                                        " endloop; m = w; }"),
                               s));
  // the parameters are those of the scene
  Scene p = s;
  p.params = {1e30};
  EXPECT_TRUE(leavesFloatRange(compiled("m(x[3], a[1]) { m = a[1] * a[1] * x[1]; }"), p));
  p.params = {1};
  EXPECT_FALSE(leavesFloatRange(compiled("m(x[3], a[1]) { m = a[1] * a[1] * x[1]; }"), p));
}

// The CPU's resampling (a straight line of ops, or the point evaluator for a model with
// branches) gives the double value's sign at every non-finite float sample, leaves finite
// ones and a loop cap's NaN alone.
TEST(FloatRange, ResampleIsTheDoubleValuesSign) {
  for (const char* src :
       {"m(x[3], a[1]) { y = x[1] * 1e20; z = x[2] * 1e20; m = 4e40 - y * y - z * z + a[1]; }",
        "m(x[3], a[1]) { y = x[1] * 1e20; z = x[2] * 1e20; w = 4e40 - y * y - z * z;"
        " if (x[3] > 0) then w = w - 1e40; endif; m = w + a[1] + 0 * sqrt(x[3] + 0.5); }"}) {
    const hfc::Program p = compiled(src);
    hfc::DoubleResampler r(p);
    r.setParams(std::vector<double>{1e39});
    hfc::PointEvaluator ref(p);
    const std::vector<double> params{1e39};
    std::vector<float> x, y, z, f;
    for (int i = 0; i < 300; ++i) {
      x.push_back(-2.5f + 0.017f * static_cast<float>(i));
      y.push_back(1.5f - 0.011f * static_cast<float>(i));
      z.push_back(-1.0f + 0.0071f * static_cast<float>(i));
      f.push_back(i % 7 == 3 ? 1.5f : (i % 2 ? INFINITY : NAN));
    }
    f[5] = std::bit_cast<float>(hfc::kLoopCapNaNBits);
    std::vector<float> g = f;
    r.resample(x.data(), y.data(), z.data(), g.data(), static_cast<int>(g.size()));
    int checked = 0;
    for (size_t i = 0; i < f.size(); ++i) {
      if (i == 5 || f[i] == 1.5f) {
        EXPECT_EQ(std::bit_cast<uint32_t>(g[i]), std::bit_cast<uint32_t>(f[i])) << src << " " << i;
        continue;
      }
      const double pt[3] = {x[i], y[i], z[i]};
      const hfc::PointResult pr = ref.eval(pt, params);
      if (pr.status != hfc::EvalStatus::Ok)
        EXPECT_TRUE(std::isnan(g[i])) << src << " " << i;
      else
        EXPECT_EQ(g[i], pr.value > 0 ? FLT_MAX : -FLT_MAX) << src << " " << i;
      ++checked;
    }
    EXPECT_GT(checked, 200);
  }
}

Scene overflowScene() {
  const std::string path = std::string(FREP_ASSETS_DIR) + "/models/stability/overflow.hf";
  Scene s = loadSceneFile(findSceneFor(path));
  s.width = s.height = 64;
  s.method.method = Method::Approx;
  return s;
}

// The GPU emits hf_value_d only where the model can leave float's range.
TEST(FloatRange, GpuChainHasTheDoubleFormOnlyWhereNeeded) {
  test::skipUnlessAvailable(test::backendNamed("gpu"));
  if (IsSkipped()) return;
  for (const char* name : {"overflow", "sphere"}) {
    const std::string path = std::string(FREP_ASSETS_DIR) + "/models/stability/" + name + ".hf";
    hfc::CompiledModel cm = hfc::compileFile(path);
    ASSERT_TRUE(cm.ok);
    Scene s = loadSceneFile(findSceneFor(path));
    s.width = s.height = 32;
    for (Method m : {Method::Approx, Method::Interval}) {
      s.method.method = m;
      bool sawDouble = false;
      GpuOptions o;
      o.glslHook = [&](hfc::GlslModel& g) {
        sawDouble = sawDouble || g.code.find("#define HF_DOUBLE_VALUE") != std::string::npos;
      };
      RenderInfo info;
      makeGpuRenderer(cm.program, path, o)->render(s, info);
      EXPECT_EQ(sawDouble, std::string(name) == "overflow") << name << " " << hfc::rayMethodName(m);
    }
  }
}

// Every op family in the double form (the float-only ones through float), with a branch:
// the sphere at scale 1e20 plus small terms; GPU and CPU agree, and both draw it.
TEST(FloatRange, DoubleFormOfEveryOpAgreesWithTheCpu) {
  test::skipUnlessAvailable(test::backendNamed("gpu"));
  if (IsSkipped()) return;
  const hfc::Program p = compiled(
      "ops(x[3], a[1]) { array y[3], c[3];"
      " y[1] = x[1] * 1e20; y[2] = x[2] * 1e20; y[3] = x[3] * 1e20; c = [0, 0, 0];"
      " w = sin(x[1]) + cos(x[2]) + tan(x[3] * 0.1) + asin(x[1] * 0.1) + acos(x[2] * 0.1)"
      " + atan(x[3]) + atan2(x[1], x[2] + 5) + sinh(x[1] * 0.1) + cosh(x[2] * 0.1)"
      " + tanh(x[3]) + exp(x[1] * 0.1) + log(x[2] ^ 2 + 1) + logd(x[3] ^ 2 + 1)"
      " + sqrt(x[1] ^ 2 + 1) + abs(x[2]) + floor(x[3]) + ceil(x[1]) + int(x[2]) + frac(x[3])"
      " + mod(x[1] + 10, 3) + max(x[1], x[2]) + min(x[2], x[3]) + sign(x[1]) + x[1] ^ 3"
      " + (x[2] ^ 2 + 1) ^ 1.5 + x[3] / 7;"
      " if (x[1] > 0 & x[2] < 1 | x[3] >= 2) then w = w + 1; endif;"
      " ops = hfSphere(y, c, 3e20) + 1e30 * w; }");
  const Scene s = overflowScene();
  RenderInfo gi, ci;
  const Frame g = test::backendNamed("gpu").make(p, "ops.hf")->render(s, gi);
  const Frame c = makeCpuRenderer(p, CpuOptions{})->render(s, ci);
  EXPECT_GT(test::hitPixels(c), 64 * 64 / 4);
  const CompareResult r = compareFrames(g, c, CompareThresholds{});
  EXPECT_EQ(r.maskDiff - r.maskDiffSilhouette, 0);
  EXPECT_LT(r.normalOver, r.bothHit / 100);
}

}  // namespace
}  // namespace frep
