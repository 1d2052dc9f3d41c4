// Each rule of docs/ray_methods.md on a small model, per method, on both backends: a zero
// touched without a sign change is no surface; NaN is outside and never reaches a pixel;
// run-time domain errors (division by zero, an index out of range, mod by 0, sqrt of a
// negative) have no value, the same on both backends; a ray that meets a loop cap ends there,
// counted the same on both backends, at most once per ray; a constant index out of range is
// warned about at compile time with its line and column.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/compare.h"
#include "cpu/cpu_renderer.h"
#include "hfc/compile.h"
#include "render/camera.h"
#include "tests/renderer/assets.h"
#include "tests/renderer/backend.h"
#include "tests/stability/hit_pixels.h"

namespace frep::test {
namespace {

class Semantics : public BackendTest {
 protected:
  // The model in the box +-5 at size x size; eyeX != 0: the camera on the x axis at eyeX.
  Frame renderText(const std::string& src, Method m, RenderInfo* info = nullptr, int size = 48,
                   float eyeX = 0) {
    hfc::Program p;
    std::string err;
    EXPECT_TRUE(compileText(src, p, &err)) << err;
    Scene s;
    s.width = s.height = size;
    s.boxMin = {-5, -5, -5};
    s.boxMax = {5, 5, 5};
    s.method.method = m;
    s.method.prune = false;  // per-cell tapes count capped calls, not rays
    if (eyeX != 0) {
      s.camera.autoFrame = false;
      s.camera.eye = {eyeX, 0, 0};
      s.camera.target = {0, 0, 0};
    }
    return render(p, s, info);
  }
  static long nonFinite(const Frame& f) {
    long n = 0;
    for (size_t i = 0; i < f.pixels(); ++i)
      for (int k = 0; k < 4; ++k) n += !std::isfinite(f.color[4 * i + k]);
    return n;
  }
};

constexpr Method kSearches[] = {Method::Approx, Method::Interval};

// -(y^2) is 0 on the plane y = 0 and negative elsewhere: with or without a real sphere beside
// it, the plane is never hit, by any method.
TEST_P(Semantics, ZeroTouchedWithoutSignChangeIsNoSurface) {
  const std::string plane = "m(x[3], a[1]) { m = -(x[2] * x[2]); }";
  const std::string withSphere =
      "m(x[3], a[1]) { array c[3]; c = [2, 0, 0]; m = hfSphere(x, c, 2) | -(x[2] * x[2]); }";
  for (Method m : {Method::Approx, Method::Interval, Method::Analytic}) {
    EXPECT_EQ(hitPixels(renderText(plane, m)), 0) << hfc::rayMethodName(m);
    const Frame f = renderText(withSphere, m);
    const Frame sphereOnly =
        renderText("m(x[3], a[1]) { array c[3]; c = [2, 0, 0]; m = hfSphere(x, c, 2); }", m);
    EXPECT_NEAR(hitPixels(f), hitPixels(sphereOnly), 2) << hfc::rayMethodName(m);
  }
}

// No value anywhere (a NaN function): an empty frame, no NaN in it.
TEST_P(Semantics, NaNIsOutsideAndNeverAPixel) {
  for (Method m : kSearches) {
    const Frame f = renderText("m(x[3], a[1]) { m = sqrt(-1 - x[1] * x[1]); }", m);
    EXPECT_EQ(hitPixels(f), 0) << hfc::rayMethodName(m);
    EXPECT_EQ(nonFinite(f), 0) << hfc::rayMethodName(m);
  }
}

// sqrt of a negative over half of space: the half x < 0 of the sphere has no value, so only
// rays that meet the sphere at x >= 0 hit, and the interval method adds nothing there.
TEST_P(Semantics, DomainHoleCutsTheSolid) {
  const std::string src =
      "m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; m = hfSphere(x, c, 4) + 0.01 * sqrt(x[1]); }";
  RenderInfo info;
  const Frame a = renderText(src, Method::Approx, &info);
  const Frame i = renderText(src, Method::Interval, &info);
  const long h = hitPixels(a);
  EXPECT_GT(h, 100);
  EXPECT_NEAR(hitPixels(i), h, 3);
  // the camera looks from +x+y+z: every hit point has x >= 0 (within a step)
  for (const Frame* f : {&a, &i}) {
    Scene s;
    s.width = s.height = 48;
    const CameraFrame cam = cameraFrame(s);
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 48; ++x) {
        const size_t k = static_cast<size_t>(y) * 48 + x;
        if (f->hit[k] == 0.0f) continue;
        const Vec3 d = primaryDirection(cam, x, y, 48, 48);
        EXPECT_GE(cam.eye[0] + f->depth[k] * d[0], -0.06f) << x << "," << y;
      }
  }
}

// Run-time domain errors have no value (NaN: outside) on every backend, as the original
// interpreter's NaN: nothing is hit.
TEST_P(Semantics, RunTimeDomainErrorsHaveNoValue) {
  const char* const models[] = {
      "m(x[3], a[1]) { m = 1 / (x[1] - x[1]); }",   // division by zero
      "m(x[3], a[1]) { m = x[7] + 100; }",          // index past x[3]
      "m(x[3], a[1]) { m = mod(x[1], 0) + 100; }",  // mod by 0
      "m(x[3], a[1]) { array b[2]; b = [1, 2]; i = 3 + 0 * x[1]; m = b[i] + 100; }",
  };
  // (the interval method is left out for the division: the enclosure of 1/(x - x) is the
  // whole line on every range, so it bisects every ray down to the tolerance)
  for (const char* src : models)
    for (Method m : kSearches) {
      if (m == Method::Interval && src == models[0]) continue;
      const Frame f = renderText(src, m);
      EXPECT_EQ(hitPixels(f), 0) << src << " " << hfc::rayMethodName(m);
      EXPECT_EQ(nonFinite(f), 0) << src << " " << hfc::rayMethodName(m);
    }
}

// A while loop that never ends for x > 0, before a sphere, seen from the front-right-top (the
// automatic camera): nearly every ray starts in x > 0, meets the cap at once and ends as a
// miss, counted, at most once per pixel; the few that reach the sphere at x <= 0 first hit it.
TEST_P(Semantics, LoopCapEndsTheRayAndIsCounted) {
  const std::string src =
      "m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; i = 0; while (x[1] > 0) loop i = i + 1; "
      "endloop; m = hfSphere(x, c, 4) - 0 * i; }";
  RenderInfo info;
  const Frame f = renderText(src, Method::Approx, &info, 32);
  EXPECT_GT(info.loopCapHits, 100);
  EXPECT_LE(info.loopCapHits, 32 * 32);
  EXPECT_LT(hitPixels(f), 32);
  EXPECT_EQ(nonFinite(f), 0);
}

FREP_INSTANTIATE_FOR_BACKENDS(Semantics);

// The two backends end the same rays at the loop cap and count them alike.
TEST(LoopCap, SameCountOnBothBackends) {
  skipUnlessAvailable(backendNamed("gpu"));
  if (testing::Test::IsSkipped()) return;
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(compileText(
      "m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; i = 0; while (x[1] > 0) loop i = i + 1; "
      "endloop; m = hfSphere(x, c, 4) - 0 * i; }",
      p, &err))
      << err;
  Scene s;
  s.width = s.height = 32;
  s.method.method = Method::Approx;
  s.method.prune = false;  // per-cell tapes count capped calls, not rays
  RenderInfo gi, ci;
  const Frame g = backendNamed("gpu").make(p, "test.hf")->render(s, gi);
  const Frame c = makeCpuRenderer(p, CpuOptions{})->render(s, ci);
  EXPECT_EQ(gi.loopCapHits, ci.loopCapHits);
  CompareResult r = compareFrames(g, c, CompareThresholds{});
  EXPECT_EQ(r.maskDiff - r.maskDiffSilhouette, 0);
}

// A constant index out of range is a compile-time warning at its line and column.
TEST(ConstantIndex, OutOfRangeIsWarnedWithItsPosition) {
  hfc::CompiledModel m = hfc::compileSource("m(x[3], a[1])\n{\n  m = x[7];\n}\n", "idx.hf");
  ASSERT_TRUE(m.ok);
  bool found = false;
  for (const auto& d : m.diagnostics) {
    const std::string text = hfc::formatDiagnostic(d);
    if (text.find("idx.hf:3:9") != std::string::npos && text.find("warning") != std::string::npos &&
        text.find("index 7") != std::string::npos)
      found = true;
  }
  EXPECT_TRUE(found);
  hfc::CompiledModel ok = hfc::compileSource("m(x[3], a[1]) { m = x[3]; }", "ok.hf");
  ASSERT_TRUE(ok.ok);
  EXPECT_TRUE(ok.diagnostics.empty());
}

}  // namespace
}  // namespace frep::test
