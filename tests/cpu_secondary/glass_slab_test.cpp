// A glass slab displaces a pattern by Snell's lateral shift: the slab 2 <= z <= 4
// (ior 1.5) lies over a plane that is red for x < 0 and blue for x > 0. Along the centre row
// each pixel's colour must be the side where the refracted ray lands, x_straight shifted by
// d t sin(theta - theta') / cos(theta') (measured across the ray; / cos(theta) along the
// plane), and for several pixels that differs from where the unrefracted ray would land.
#include <gtest/gtest.h>

#include <cmath>

#include "frep/scene/camera.h"
#include "tests/cpu_methods/render_helpers.h"

namespace frep::cpu::test {
namespace {

TEST(GlassSlab, PatternShiftsBySnellsLaw) {
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(compileAsset("models/tests/glass_slab.hf", p, &err)) << err;
  Scene s = loadSceneFile(assetPath("scenes/tests/glass_slab.scene"));
  const double ior = s.material.ior, thick = 2.0, top = 4.0;
  Frame f = renderWith(p, s, false);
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
    const double inside = thick / cosT2;  // path length inside the slab
    const double after = (top - thick) / cosT;  // from the slab's lower face to z = 0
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

}  // namespace
}  // namespace frep::cpu::test
