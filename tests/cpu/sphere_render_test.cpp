// The CPU renderer on a hand-built sphere: depth and normals against the closed form, every
// frame layer filled, the model colour function, central-difference normals, and reference
// mode agreeing with the fast mode.
#include <gtest/gtest.h>

#include <cmath>

#include "cpu/cpu_renderer.h"
#include "frep/scene/camera.h"
#include "frep/scene/shading.h"
#include "tests/cpu/cpu_fixtures.h"

namespace frep::cpu::test {
namespace {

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

// Checks every pixel of a sphere render against the closed form; returns the hit count.
int checkAgainstClosedForm(const Scene& s, const Frame& f, double depthTol, double normalDeg) {
  CameraFrame cam = cameraFrame(s);
  int hits = 0;
  for (int py = 0; py < s.height; ++py) {
    for (int px = 0; px < s.width; ++px) {
      const size_t i = static_cast<size_t>(py) * s.width + px;
      Vec3 d = primaryDirection(cam, px, py, s.width, s.height);
      double t = 0, chord = 0;
      bool exact = sphereEntry(cam.eye, d, kCentre, kRadius, t, chord);
      SCOPED_TRACE(testing::Message() << "pixel " << px << "," << py);
      if (!exact) {
        EXPECT_EQ(f.hit[i], 0.0f);
        EXPECT_TRUE(std::isinf(f.depth[i]));
        EXPECT_EQ(f.normal[3 * i] * f.normal[3 * i] + f.normal[3 * i + 2] * f.normal[3 * i + 2], 0.0f);
        continue;
      }
      // A path inside shorter than two steps may be stepped over: the method's known limit.
      if (chord < 2.0 * s.method.step) continue;
      EXPECT_EQ(f.hit[i], 1.0f);
      if (f.hit[i] != 1.0f) continue;
      ++hits;
      EXPECT_NEAR(f.depth[i], t, depthTol);
      Vec3 p = addv(cam.eye, scale(d, static_cast<float>(t)));
      Vec3 n = normalize(sub(p, kCentre));
      Vec3 got{f.normal[3 * i], f.normal[3 * i + 1], f.normal[3 * i + 2]};
      EXPECT_NEAR(dot(got, got), 1.0f, 1e-5f);
      EXPECT_GT(dot(got, n), std::cos(normalDeg * M_PI / 180.0));
      EXPECT_GE(f.steps[i], 1.0f);
      EXPECT_EQ(f.color[4 * i + 3], 1.0f);
    }
  }
  return hits;
}

TEST(CpuSphere, DepthAndNormalMatchClosedForm) {
  Scene s = axisScene(41);
  Frame f = renderSphere(s, {});
  ASSERT_EQ(f.width, 41);
  ASSERT_EQ(f.depth.size(), 41u * 41u);
  int hits = checkAgainstClosedForm(s, f, kFastDepthTol, 0.1);
  EXPECT_GT(hits, 150);
  // The centre pixel looks down the z axis (eye at z = 10).
  const size_t c = 20 * 41 + 20;
  Vec3 d = primaryDirection(cameraFrame(s), 20, 20, 41, 41);
  double t, chord;
  ASSERT_TRUE(sphereEntry(s.camera.eye, d, kCentre, kRadius, t, chord));
  EXPECT_NEAR(f.depth[c], t, kFastDepthTol);
}

TEST(CpuSphere, MissLayersAndBackground) {
  Scene s = axisScene(17);
  Frame f = renderSphere(s, {});
  // Corner pixel misses: background colour, depth inf, steps counted through the box or 0.
  Vec3 d = primaryDirection(cameraFrame(s), 0, 0, 17, 17);
  Vec3 bg = backgroundColor(s, d);
  EXPECT_EQ(f.hit[0], 0.0f);
  EXPECT_TRUE(std::isinf(f.depth[0]));
  for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(f.color[k], bg[k]);
  EXPECT_EQ(f.color[3], 1.0f);
}

TEST(CpuSphere, StepsFollowTheSignSearch) {
  Scene s = axisScene(21);
  s.method.step = 0.1f;
  Frame f = renderSphere(s, {});
  // Centre ray: enters the box at z = 2 (t0 = 8); the first sample inside the sphere is
  // k = ceil((t - t0) / step).
  const size_t c = 10 * 21 + 10;
  Vec3 d = primaryDirection(cameraFrame(s), 10, 10, 21, 21);
  double t, chord;
  ASSERT_TRUE(sphereEntry(s.camera.eye, d, kCentre, kRadius, t, chord));
  EXPECT_EQ(f.steps[c], std::ceil((t - 8.0) / 0.1));
  // A ray through the box that misses the sphere takes ceil(box path / step) steps.
  const size_t side = 10 * 21 + 3;
  EXPECT_EQ(f.hit[side], 0.0f);
  EXPECT_GT(f.steps[side], 10.0f);
  EXPECT_EQ(f.steps[0], 0.0f);  // the corner ray misses the box
}

TEST(CpuSphere, StartsInsideTheClippedSolid) {
  // Box cuts the sphere: rays entering the box inside the solid hit at the box face, t0.
  Scene s = axisScene(21);
  s.boxMax[2] = 0.5f;  // the sphere reaches z = 1.3
  Frame f = renderSphere(s, {});
  const size_t c = 10 * 21 + 10;
  ASSERT_EQ(f.hit[c], 1.0f);
  EXPECT_NEAR(f.depth[c], 10.0f - 0.5f, 1e-5);
  EXPECT_EQ(f.steps[c], 1.0f);
}

TEST(CpuSphere, ModelColourFromAttributes) {
  Scene s = axisScene(21);
  const Vec3 rgb{1.5f, 0.25f, -0.5f};  // clamped to 0..1 by the shader
  Frame f = renderSphere(s, {}, &rgb);
  const size_t c = 10 * 21 + 10;
  ASSERT_EQ(f.hit[c], 1.0f);
  Vec3 d = primaryDirection(cameraFrame(s), 10, 10, 21, 21);
  Vec3 p = addv(s.camera.eye, scale(d, f.depth[c]));
  Vec3 n{f.normal[3 * c], f.normal[3 * c + 1], f.normal[3 * c + 2]};
  Vec3 want = shadeBlinnPhong(s, p, n, d, Vec3{1.0f, 0.25f, 0.0f});
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(f.color[4 * c + k], want[k], 1e-5f);
  // Without attributes the material colour is used: a different red/blue balance.
  Frame plain = renderSphere(s, {});
  EXPECT_NE(plain.color[4 * c + 2], f.color[4 * c + 2]);
}

TEST(CpuSphere, CentralDifferenceNormals) {
  Scene s = axisScene(31);
  s.method.normals = NormalMode::CentralDifference;
  Frame f = renderSphere(s, {});
  EXPECT_GT(checkAgainstClosedForm(s, f, kFastDepthTol, 0.15), 100);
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

// The interval method is available on the CPU (tests/cpu_methods covers it fully).
TEST(CpuSphere, IntervalMethodIsSupported) {
  Scene s = axisScene(9);
  s.method.method = Method::Interval;
  auto r = makeCpuRenderer(sphereProgram(kCentre, kRadius), {});
  RenderInfo info;
  Frame f = r->render(s, info);
  EXPECT_EQ(info.methodUsed, "interval");
  EXPECT_EQ(f.hit[4 * 9 + 4], 1.0f);
}

TEST(CpuReference, AgreesWithFastModeAndClosedForm) {
  Scene s = axisScene(25);
  Frame fast = renderSphere(s, {});
  RenderInfo info;
  Frame ref = renderSphere(s, {0, true}, nullptr, &info);
  EXPECT_NE(info.device.find("reference"), std::string::npos);
  // The reference is much closer to the closed form than the fast mode's tolerance.
  checkAgainstClosedForm(s, ref, 2e-6, 0.05);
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
