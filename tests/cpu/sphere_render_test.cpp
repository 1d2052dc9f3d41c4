// The CPU renderer on a hand-built sphere, what only it has: the thread count not changing the
// image, its device line, and reference mode agreeing with the fast mode and the closed form
// (what every backend must do with the sphere is in tests/renderer/sphere_render_test.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "cpu/cpu_renderer.h"
#include "render/camera.h"
#include "tests/renderer/sphere_fixtures.h"

namespace frep::cpu::test {
namespace {

using frep::test::axisScene;
using frep::test::checkSphere;
using frep::test::sphereProgram;

constexpr Vec3 kCentre{0.2f, -0.1f, 0.3f};
constexpr double kRadius = 1.0;
// The fast method's depth error on the sphere: the scene tolerance (1e-4, world units)
// plus float rounding of t (~30 units from the eye).
constexpr double kFastDepthTol = 1.2e-4;

Frame renderSphere(const Scene& s, const CpuOptions& opts, const Vec3* rgb = nullptr,
                   RenderInfo* infoOut = nullptr) {
  auto r = makeCpuRenderer(sphereProgram(kCentre, kRadius, rgb), opts);
  RenderInfo info;
  Frame f = r->render(s, info);
  if (infoOut) *infoOut = info;
  return f;
}

TEST(CpuSphere, ThreadCountDoesNotChangeTheImage) {
  Scene s = axisScene(37);
  Frame one = renderSphere(s, {1, false});
  Frame three = renderSphere(s, {3, false});
  EXPECT_EQ(one.depth, three.depth);
  EXPECT_EQ(one.normal, three.normal);
  EXPECT_EQ(one.color, three.color);
  EXPECT_EQ(one.steps, three.steps);
}

TEST(CpuSphere, DeviceLineAndMethod) {
  RenderInfo info;
  renderSphere(axisScene(9), {2, false}, nullptr, &info);
  EXPECT_NE(info.device.find("CPU Embree 3."), std::string::npos) << info.device;
  EXPECT_NE(info.device.find("2 threads"), std::string::npos) << info.device;
  EXPECT_EQ(info.methodUsed, "approx");
  EXPECT_GE(info.milliseconds, 0.0);
}

TEST(CpuReference, AgreesWithFastModeAndClosedForm) {
  Scene s = axisScene(25);
  Frame fast = renderSphere(s, {});
  RenderInfo info;
  Frame ref = renderSphere(s, {0, true}, nullptr, &info);
  EXPECT_NE(info.device.find("reference"), std::string::npos);
  // The reference is much closer to the closed form than the fast mode's tolerance.
  checkSphere(s, ref, kCentre, kRadius, {2e-6, 0.05, 1e-3f});
  int both = 0;
  for (size_t i = 0; i < fast.pixels(); ++i) {
    if (fast.hit[i] == 0.0f || ref.hit[i] == 0.0f) continue;
    ++both;
    EXPECT_NEAR(fast.depth[i], ref.depth[i], kFastDepthTol);
  }
  EXPECT_GT(both, 60);
  // Steps are counted in the reference's finer steps.
  const size_t c = 12 * 25 + 12;
  EXPECT_GT(ref.steps[c], 4 * fast.steps[c]);
}

}  // namespace
}  // namespace frep::cpu::test
