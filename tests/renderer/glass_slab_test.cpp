// A glass slab displaces what lies behind it by Snell's lateral shift, on every backend: the
// scene file's slab 2 <= z <= 4 (ior 1.5) over a plane red for x < 0 and blue for x > 0, each
// centre-row pixel showing the side where the refracted ray lands; and, with every root-search
// method, a slab |z| <= 0.5 in front of a wall that exists only for x >= 0, every slab pixel's
// colour recomputed from the refracted path with render/'s shading and environment.
#include <gtest/gtest.h>

#include <cmath>

#include "render/camera.h"
#include "render/environment.h"
#include "render/shading.h"
#include "tests/renderer/assets.h"
#include "tests/renderer/backend.h"
#include "tests/renderer/optics.h"

namespace frep::test {
namespace {

class GlassSlab : public BackendTest {};

// Along the centre row the refracted ray lands at x_straight shifted by
// d t sin(theta - theta') / cos(theta') (measured across the ray; / cos(theta) along the
// plane), and for several pixels that differs from where the unrefracted ray would land.
TEST_P(GlassSlab, PatternShiftsBySnellsLaw) {
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(compileAsset("models/tests/glass_slab.hf", p, &err)) << err;
  Scene s = loadSceneFile(assetPath("scenes/tests/glass_slab.scene"));
  const double ior = s.material.ior, thick = 2.0, top = 4.0;
  const Frame f = render(p, s, nullptr, assetPath("models/tests/glass_slab.hf"));
  const CameraFrame cam = cameraFrame(s);
  const int y = s.height / 2;
  int compared = 0, displaced = 0;
  for (int x = 0; x < s.width; ++x) {
    const size_t i = static_cast<size_t>(y) * s.width + x;
    const Vec3 df = primaryDirection(cam, x, y, s.width, s.height);
    const double o[3] = {cam.eye[0], cam.eye[1], cam.eye[2]}, d[3] = {df[0], df[1], df[2]};
    const double te = (top - o[2]) / d[2];
    const double p1[3] = {o[0] + te * d[0], o[1] + te * d[1], o[2] + te * d[2]};
    if (std::fabs(p1[0]) > 7.5) continue;
    ASSERT_EQ(f.hit[i], 1.0f);
    ASSERT_NEAR(f.depth[i], te, 1e-3);
    // Snell: sin(theta) = ior sin(theta'), both from the slab normal (0, 0, 1).
    const double cosT = -d[2], sinT = std::sqrt(1 - cosT * cosT);
    const double sinT2 = sinT / ior, cosT2 = std::sqrt(1 - sinT2 * sinT2);
    const double th = std::asin(sinT), th2 = std::asin(sinT2);
    // where the unrefracted ray meets the plane z = 0, and the refracted one (traced)
    const double ts = -o[2] / d[2];
    const double xs = o[0] + ts * d[0], ys = o[1] + ts * d[1];
    const double hx = d[0] / sinT, hy = d[1] / sinT;  // unit horizontal direction of d
    const double inside = thick / cosT2;              // path length inside the slab
    const double after = (top - thick) / cosT;        // from the slab's lower face to z = 0
    const double x3 = p1[0] + inside * sinT2 * hx + after * sinT * hx;
    const double y3 = p1[1] + inside * sinT2 * hy + after * sinT * hy;
    const double lateral = thick * std::sin(th - th2) / std::cos(th2);
    ASSERT_NEAR(x3, xs - lateral / cosT * hx, 1e-9);
    ASSERT_NEAR(y3, ys - lateral / cosT * hy, 1e-9);
    if (std::fabs(x3) < 0.15) continue;  // the edge itself (pixel footprint ~0.09)
    ++compared;
    const bool wantRed = x3 < 0;
    const bool red = f.color[4 * i] > f.color[4 * i + 2];
    EXPECT_EQ(red, wantRed) << "pixel " << x << ": x_refracted " << x3 << ", x_straight " << xs;
    if ((xs < 0) != wantRed) ++displaced;
  }
  EXPECT_GT(compared, 80);
  EXPECT_GE(displaced, 3);  // the shift spans several pixels: a straight ray would be wrong
}

FREP_INSTANTIATE_FOR_BACKENDS(GlassSlab);

class GlassSlabPerMethod : public BackendCaseTest<Method> {};

// The slab |z| <= 0.5 before a wall z in [-3, -2.5] for x >= 0 only, seen at an angle: the
// wall's edge seen through the slab moves by the lateral shift Snell's law gives (ior 1.5).
// Expected colour: F local(slab) + (1 - F) refracted, where the refracted ray leaves parallel
// to d, displaced, and shows the wall's shading or the environment.
TEST_P(GlassSlabPerMethod, DisplacesTheWallEdgeBySnell) {
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(
      compileText("m(x[3], a[1]) { array v[3], w[3]; v = [-4, -4, -0.5]; w = [0, -4, -3];\n"
                  "  m = hfBlock(x, v, 8, 8, 1) | hfBlock(x, w, 4, 8, 0.5); }\n",
                  p, &err))
      << err;
  Scene s = secondaryScene({7, 0.5f, 7}, {0, 0, -1}, 4.5f, testCase());
  s.material.transparency = 1.0f;
  s.material.ior = 1.5f;
  s.refractionDepth = 1;
  s.lights = {Light{{2, 5, 10}, {1, 1, 1}}};
  const Frame f = render(p, s);
  const float eps = std::max(10.0f * s.method.tolerance, 1e-3f);
  int checked = 0, bad = 0, moved = 0;
  forPixels(s, [&](size_t i, Vec3 d) {
    if (f.hit[i] != 1.0f) return;
    Vec3 q0 = s.camera.eye + d * f.depth[i];
    // the slab's front face, away from its edges
    if (std::fabs(q0[2] - 0.5f) > 1e-3f || std::fabs(q0[0]) > 3.8f || std::fabs(q0[1]) > 3.8f)
      return;
    Vec3 n{0, 0, 1};
    Vec3 t1 = refractv(d, n, 1 / 1.5f);
    Vec3 e = q0 - n * eps;
    Vec3 q = e + t1 * ((-0.5f - e[2]) / t1[2]);  // exit face z = -0.5
    Vec3 t2 = refractv(t1, {0, 0, 1}, 1.5f);
    Vec3 o = q + Vec3{0, 0, -eps};
    float tw = (-2.5f - o[2]) / t2[2];
    Vec3 w = o + t2 * tw;
    float straightX = s.camera.eye[0] + d[0] * (-2.5f - s.camera.eye[2]) / d[2];
    if (std::fabs(w[0]) < 0.03f || std::fabs(w[1]) > 3.9f || std::fabs(q[0]) > 3.9f) return;
    bool wall = w[0] > 0 && w[0] < 4 && std::fabs(w[1]) < 4;
    Vec3 refracted =
        wall ? shadeBlinnPhong(s, w, {0, 0, 1}, t2, s.material.color) : proceduralEnvironment(t2);
    Vec3 local = shadeBlinnPhong(s, q0, n, d, s.material.color);
    float F = schlick(d, n);
    Vec3 want = glm::clamp(local * F + refracted * (1 - F), 0.0f, 1.0f);
    ++checked;
    moved += wall != (straightX > 0);  // pixels where the displacement decides what shows
    if (maxDiff(f, i, want) > 0.01f) ++bad;
  });
  EXPECT_GT(checked, 500);
  EXPECT_GT(moved, 20);
  EXPECT_LT(bad, checked / 100 + 1) << bad << " of " << checked;
}

FREP_INSTANTIATE_FOR_BACKENDS_AND_CASES(GlassSlabPerMethod,
                                        testing::Values(Method::Approx, Method::Analytic,
                                                        Method::Interval),
                                        methodCaseName);

}  // namespace
}  // namespace frep::test
