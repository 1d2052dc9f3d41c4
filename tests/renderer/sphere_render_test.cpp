// Hand-built spheres on every backend: depth and normals against the closed form (gradient and
// central-difference normals, square and non-square images, axis and auto-framed views), the
// miss layers and the background, the sign search's step count, a box that cuts the solid, the
// colour from the model's attributes, the parameters a[] reaching the model, and the interval
// method on it.
#include <gtest/gtest.h>

#include <cmath>

#include "render/camera.h"
#include "render/shading.h"
#include "tests/renderer/backend.h"
#include "tests/renderer/sphere_fixtures.h"

namespace frep::test {
namespace {

// The axis view's sphere.
constexpr Vec3 kCentre{0.2f, -0.1f, 0.3f};
constexpr double kRadius = 1.0;
// The auto-framed view's sphere: radius a[1] = 6, centre (0, a[2] = 2.5, 0).
constexpr Vec3 kParamCentre{0, 2.5f, 0};
constexpr double kParamRadius = 6.0;

// The approximate method's depth error: the scene tolerance (1e-4, world units) plus float
// rounding of t (~30 units from the eye); normals from the gradient, and from central
// differences of the float model.
constexpr SphereTolerance kGradient{1.2e-4, 0.1, 1e-3f};
constexpr SphereTolerance kCentralDifference{1.2e-4, 0.15, 1e-2f};

Scene paramScene(int size = 32) {
  Scene s;
  s.width = s.height = size;
  s.params = {kParamRadius, kParamCentre[1]};
  return s;
}

class Sphere : public BackendTest {
 protected:
  Frame renderAxis(const Scene& s, const Vec3* rgb = nullptr, RenderInfo* info = nullptr) {
    return render(sphereProgram(kCentre, kRadius, rgb), s, info);
  }
};

TEST_P(Sphere, AxisViewDepthAndNormalMatchClosedForm) {
  Scene s = axisScene(41);
  RenderInfo info;
  const Frame f = renderAxis(s, nullptr, &info);
  EXPECT_EQ(info.methodUsed, "approx");
  EXPECT_GT(info.milliseconds, 0.0);
  ASSERT_EQ(f.width, 41);
  ASSERT_EQ(f.depth.size(), 41u * 41u);
  EXPECT_GT(checkSphere(s, f, kCentre, kRadius, kGradient), 150);
  // The centre pixel looks down the z axis (eye at z = 10).
  const size_t c = 20 * 41 + 20;
  const Vec3 d = primaryDirection(cameraFrame(s), 20, 20, 41, 41);
  double t, chord;
  ASSERT_TRUE(sphereEntry(s.camera.eye, d, kCentre, kRadius, t, chord));
  EXPECT_NEAR(f.depth[c], t, kGradient.depth);
}

TEST_P(Sphere, AutoFramedDepthAndNormalMatchClosedForm) {
  Scene s = paramScene();
  const Frame f = render(paramSphereProgram(), s);
  EXPECT_GT(checkSphere(s, f, kParamCentre, kParamRadius, kGradient), s.width * s.height / 40);
  // The centre pixel of an auto-framed view looks at the box centre: a hit.
  EXPECT_EQ(f.hit[(s.height / 2) * s.width + s.width / 2], 1.0f);
}

TEST_P(Sphere, CentralDifferenceNormals) {
  Scene s = axisScene(31);
  s.method.normals = NormalMode::CentralDifference;
  EXPECT_GT(checkSphere(s, renderAxis(s), kCentre, kRadius, kCentralDifference), 100);
  Scene p = paramScene();
  p.method.normals = NormalMode::CentralDifference;
  EXPECT_GT(checkSphere(p, render(paramSphereProgram(), p), kParamCentre, kParamRadius,
                        kCentralDifference),
            p.width * p.height / 40);
}

TEST_P(Sphere, NonSquareImageRowsTopDown) {
  Scene s = paramScene();
  s.width = 48;
  s.height = 24;
  EXPECT_GT(checkSphere(s, render(paramSphereProgram(), s), kParamCentre, kParamRadius, kGradient),
            s.width * s.height / 40);
}

TEST_P(Sphere, MissLayersAndBackground) {
  Scene s = axisScene(17);
  const Frame f = renderAxis(s);
  // Corner pixel misses: background colour, depth inf.
  const Vec3 d = primaryDirection(cameraFrame(s), 0, 0, 17, 17);
  const Vec3 bg = backgroundColor(s, d);
  EXPECT_EQ(f.hit[0], 0.0f);
  EXPECT_TRUE(std::isinf(f.depth[0]));
  for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(f.color[k], bg[k]);
  EXPECT_EQ(f.color[3], 1.0f);
}

TEST_P(Sphere, ParameterDrivesRadius) {
  Scene s = paramScene();
  s.params = {0.0, 0.0};  // radius 0: nothing to hit
  const Frame f = render(paramSphereProgram(), s);
  for (float h : f.hit) ASSERT_EQ(h, 0.0f);
  // Misses show the background gradient (top row brighter blue than the bottom).
  EXPECT_GT(f.color[2], f.color[4 * (f.pixels() - 1) + 2]);
}

TEST_P(Sphere, StepsFollowTheSignSearch) {
  Scene s = axisScene(21);
  s.method.step = 0.1f;
  const Frame f = renderAxis(s);
  // Centre ray: enters the box at z = 2 (t0 = 8); the first sample inside the sphere is
  // k = ceil((t - t0) / step).
  const size_t c = 10 * 21 + 10;
  const Vec3 d = primaryDirection(cameraFrame(s), 10, 10, 21, 21);
  double t, chord;
  ASSERT_TRUE(sphereEntry(s.camera.eye, d, kCentre, kRadius, t, chord));
  EXPECT_EQ(f.steps[c], std::ceil((t - 8.0) / 0.1));
  // A ray through the box that misses the sphere takes ceil(box path / step) steps.
  const size_t side = 10 * 21 + 3;
  EXPECT_EQ(f.hit[side], 0.0f);
  EXPECT_GT(f.steps[side], 10.0f);
  EXPECT_EQ(f.steps[0], 0.0f);  // the corner ray misses the box
}

TEST_P(Sphere, StartsInsideTheClippedSolid) {
  // Box cuts the sphere: rays entering the box inside the solid hit at the box face, t0.
  Scene s = axisScene(21);
  s.boxMax[2] = 0.5f;  // the sphere reaches z = 1.3
  const Frame f = renderAxis(s);
  const size_t c = 10 * 21 + 10;
  ASSERT_EQ(f.hit[c], 1.0f);
  EXPECT_NEAR(f.depth[c], 10.0f - 0.5f, 1e-5);
  EXPECT_EQ(f.steps[c], 1.0f);
}

TEST_P(Sphere, ModelColourFromAttributes) {
  Scene s = axisScene(21);
  const Vec3 rgb{1.5f, 0.25f, -0.5f};  // clamped to 0..1 by the shader
  const Frame f = renderAxis(s, &rgb);
  const size_t c = 10 * 21 + 10;
  ASSERT_EQ(f.hit[c], 1.0f);
  const Vec3 d = primaryDirection(cameraFrame(s), 10, 10, 21, 21);
  const Vec3 p = s.camera.eye + d * f.depth[c];
  const Vec3 n{f.normal[3 * c], f.normal[3 * c + 1], f.normal[3 * c + 2]};
  const Vec3 want = shadeBlinnPhong(s, p, n, d, Vec3{1.0f, 0.25f, 0.0f});
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(f.color[4 * c + k], want[k], 1e-5f);
  // Without attributes the material colour is used: a different red/blue balance.
  const Frame plain = renderAxis(s);
  EXPECT_NE(plain.color[4 * c + 2], f.color[4 * c + 2]);
}

TEST_P(Sphere, RedFromAttributesOnTheAutoFramedView) {
  Scene s = paramScene();
  const Frame f = render(paramSphereProgram(true), s);
  const size_t c = (s.height / 2) * s.width + s.width / 2;
  EXPECT_GT(f.color[4 * c + 0], f.color[4 * c + 1] + 0.2f);
  EXPECT_NEAR(f.color[4 * c + 1], f.color[4 * c + 2], 1e-6f);
  const Frame plain = render(paramSphereProgram(false), s);
  EXPECT_GT(plain.color[4 * c + 1], f.color[4 * c + 1]);  // the material colour has green
}

TEST_P(Sphere, IntervalMethodFindsIt) {
  Scene s = axisScene(9);
  s.method.method = Method::Interval;
  RenderInfo info;
  const Frame f = renderAxis(s, nullptr, &info);
  EXPECT_EQ(info.methodUsed, "interval");
  EXPECT_EQ(f.hit[4 * 9 + 4], 1.0f);
}

FREP_INSTANTIATE_FOR_BACKENDS(Sphere);

}  // namespace
}  // namespace frep::test
