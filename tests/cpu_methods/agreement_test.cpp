// On the benchmark models the interval and approximate methods (and analytic where the model
// qualifies) agree with the reference mode at 24x24 (16x16 for the biggest): hit masks and
// depths within the method tolerances (a few silhouette pixels may differ). CTest runs these
// once more per instruction set of the CPU kernels (cpu_methods_agreement.avx2, .generic).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/cpu_methods/render_helpers.h"

namespace frep::cpu::test {
namespace {

struct Case {
  const char* model;
  Method method;
};

std::string caseName(const Case& c) { return std::string(c.model) + "_" + methodName(c.method); }
void PrintTo(const Case& c, std::ostream* os) { *os << caseName(c); }

class MethodAgreement : public testing::TestWithParam<Case> {};

TEST_P(MethodAgreement, MatchesReference) {
  const Case c = GetParam();
  const std::string model = std::string("models/") + c.model + ".hf";
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(compileAsset(model, p, &err)) << err;
  Scene s = loadSceneFile(findSceneFor(assetPath(model)));
  if (std::string(c.model) == "metamorphosis" && s.params.empty()) s.params = {0.5};
  // the interval evaluator is slow on the two biggest models: 16x16 there
  const bool big = std::string(c.model) == "shikki" || std::string(c.model) == "metamorphosis";
  s.width = s.height = big ? 16 : 24;
  s.method.method = Method::Approx;
  Frame ref = renderWith(p, s, true);
  s.method.method = c.method;
  RenderInfo info;
  Frame f = renderWith(p, s, false, &info);
  int both = 0, differ = 0, far = 0;
  for (size_t i = 0; i < f.pixels(); ++i) {
    if ((ref.hit[i] != 0.0f) != (f.hit[i] != 0.0f)) {
      ++differ;
      continue;
    }
    if (ref.hit[i] == 0.0f) continue;
    ++both;
    // a step (0.05) can jump a feature thinner than itself: those pixels are counted
    if (std::fabs(f.depth[i] - ref.depth[i]) > 1e-3f * std::max(1.0f, ref.depth[i])) ++far;
  }
  EXPECT_GT(both, 10) << c.model;
  EXPECT_LE(differ, static_cast<int>(f.pixels() / 50)) << c.model << " " << info.methodUsed;
  EXPECT_LE(far, std::max(1, both / 50)) << c.model << " " << info.methodUsed;
}

INSTANTIATE_TEST_SUITE_P(
    Models, MethodAgreement,
    testing::Values(Case{"sphere", Method::Interval}, Case{"torus", Method::Interval},
                    Case{"cup", Method::Interval}, Case{"cup", Method::Analytic},
                    Case{"torus", Method::Analytic}, Case{"shikki", Method::Interval},
                    Case{"noise_csg", Method::Interval}, Case{"fractal", Method::Interval},
                    Case{"metamorphosis", Method::Interval}),
    [](const testing::TestParamInfo<Case>& i) { return caseName(i.param); });

}  // namespace
}  // namespace frep::cpu::test
