// The benchmark models (assets/models) with their scene files at 64x64 on every backend: a
// plausible share of hit pixels, finite positive depths, unit normals, colours in range, no
// loop-cap stops; and the interval and analytic methods agreeing with the approximate one at
// 48x48 where they both hit.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/renderer/assets.h"
#include "tests/renderer/backend.h"

namespace frep::test {
namespace {

std::string modelFile(const std::string& name) { return "models/" + name + ".hf"; }

class BenchmarkModel : public BackendCaseTest<const char*> {};

TEST_P(BenchmarkModel, RendersPlausibleLayers) {
  const std::string name = testCase();
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(compileAsset(modelFile(name), p, &err)) << err;
  const Scene s = sceneFor(modelFile(name), 64);
  RenderInfo info;
  const Frame f = render(p, s, &info, assetPath(modelFile(name)));
  ASSERT_EQ(f.pixels(), 64u * 64u);
  long hits = 0;
  for (size_t i = 0; i < f.pixels(); ++i) {
    for (int k = 0; k < 4; ++k) {
      ASSERT_TRUE(f.color[4 * i + k] >= 0.0f && f.color[4 * i + k] <= 1.0f) << "pixel " << i;
    }
    ASSERT_TRUE(std::isfinite(f.steps[i])) << "pixel " << i;
    if (f.hit[i] == 0.0f) {
      ASSERT_TRUE(std::isinf(f.depth[i])) << "pixel " << i;
      continue;
    }
    ASSERT_EQ(f.hit[i], 1.0f) << "pixel " << i;
    ++hits;
    ASSERT_TRUE(std::isfinite(f.depth[i]) && f.depth[i] > 0.0f) << "pixel " << i;
    const float* n = &f.normal[3 * i];
    ASSERT_TRUE(std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2])) << "pixel " << i;
    ASSERT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0f, 1e-4f) << "pixel " << i;
    ASSERT_GE(f.steps[i], 1.0f) << "pixel " << i;
  }
  const double share = static_cast<double>(hits) / f.pixels();
  EXPECT_GE(share, 0.05) << name;
  EXPECT_LE(share, 0.95) << name;
  EXPECT_EQ(info.loopCapHits, 0);
  RecordProperty("hit_share", std::to_string(share));
}

FREP_INSTANTIATE_FOR_BACKENDS_AND_CASES(BenchmarkModel,
                                        testing::Values("cup", "shikki", "noise_csg",
                                                        "metamorphosis", "fractal", "sphere"),
                                        std::string);

// An exact method against the approximate one on a model: the method asked for, the one the
// renderer reports.
struct MethodCase {
  const char* model;
  Method method;
  const char* used;
};

std::string modelCaseName(const MethodCase& c) {
  return std::string(c.model) + "_" + methodName(c.method);
}
void PrintTo(const MethodCase& c, std::ostream* os) { *os << modelCaseName(c); }

class ExactMethod : public BackendCaseTest<MethodCase> {};

TEST_P(ExactMethod, AgreesWithApprox) {
  const MethodCase c = testCase();
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(compileAsset(modelFile(c.model), p, &err)) << err;
  Scene s = sceneFor(modelFile(c.model), 48);
  auto r = renderer(p, assetPath(modelFile(c.model)));
  RenderInfo info;
  s.method.method = Method::Approx;
  const Frame a = r->render(s, info);
  s.method.method = c.method;
  const Frame b = r->render(s, info);
  EXPECT_EQ(info.methodUsed, c.used) << info.methodReason;
  // The sign search may step over thin features the exact methods find: allow a few pixels.
  size_t same = 0, both = 0, close = 0;
  for (size_t i = 0; i < a.pixels(); ++i) {
    same += a.hit[i] == b.hit[i];
    if (a.hit[i] == 1.0f && b.hit[i] == 1.0f) {
      ++both;
      close += std::fabs(a.depth[i] - b.depth[i]) < 2e-2f;
    }
  }
  EXPECT_GT(double(same) / a.pixels(), 0.98) << c.model;
  EXPECT_GT(double(close) / both, 0.98) << c.model;
  EXPECT_GT(both, a.pixels() / 50) << c.model;
}

FREP_INSTANTIATE_FOR_BACKENDS_AND_CASES(
    ExactMethod,
    testing::Values(MethodCase{"sphere", Method::Interval, "interval"},
                    MethodCase{"sphere", Method::Analytic, "analytic"},
                    MethodCase{"cup", Method::Auto, "analytic"},
                    MethodCase{"noise_csg", Method::Interval, "interval"}),
    modelCaseName);

}  // namespace
}  // namespace frep::test
