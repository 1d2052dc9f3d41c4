// A mirror sphere shows the environment: with reflectivity 1 every pixel's colour is
// environmentColor of the reflected direction, computed here from the closed-form sphere hit,
// for the cube map of assets/env/box (loaded through OpenImageIO) and the procedural default.
#include <gtest/gtest.h>

#include <cmath>

#include "frep/scene/camera.h"
#include "frep/scene/environment.h"
#include "tests/cpu_methods/render_helpers.h"

namespace frep::cpu::test {
namespace {

void checkMirror(bool cubeMap) {
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(compileAsset("models/tests/mirror_sphere.hf", p, &err)) << err;
  Scene s = loadSceneFile(assetPath("scenes/tests/mirror_sphere.scene"));
  ASSERT_FALSE(s.environment.empty());
  EnvironmentMap env;
  if (cubeMap) {
    env = loadEnvironmentMap(s.environment);
    ASSERT_EQ(env.size, 128);
  } else {
    s.environment.clear();
  }
  Frame f = renderWith(p, s, false);
  const CameraFrame cam = cameraFrame(s);
  int hits = 0, checked = 0;
  bool centreChecked = false;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const size_t i = static_cast<size_t>(y) * s.width + x;
      const Vec3 d = primaryDirection(cam, x, y, s.width, s.height);
      const double o[3] = {cam.eye[0], cam.eye[1], cam.eye[2]};
      const double b = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
      const double disc = b * b - (o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - 9.0);
      if (disc < 0.05) continue;  // silhouette pixels: skip
      ++hits;
      ASSERT_EQ(f.hit[i], 1.0f);
      const double t = -b - std::sqrt(disc);
      double n[3], dn = 0;
      for (int k = 0; k < 3; ++k) n[k] = (o[k] + t * d[k]) / 3.0, dn += d[k] * n[k];
      const Vec3 r{static_cast<float>(d[0] - 2 * dn * n[0]), static_cast<float>(d[1] - 2 * dn * n[1]),
                   static_cast<float>(d[2] - 2 * dn * n[2])};
      const Vec3 want = environmentColor(env, r);
      // skip directions where the environment changes fast (checker edges, face seams)
      bool smooth = true;
      for (Vec3 e : {Vec3{2e-3f, 0, 0}, Vec3{0, 2e-3f, 0}, Vec3{0, 0, 2e-3f}}) {
        const Vec3 w2 = environmentColor(env, normalize(addv(r, e)));
        for (int k = 0; k < 3; ++k) smooth = smooth && std::fabs(w2[k] - want[k]) < 5e-3f;
      }
      if (!smooth) continue;
      ++checked;
      if (x == s.width / 2 && y == s.height / 2) centreChecked = true;
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(f.color[4 * i + k], std::clamp(want[k], 0.0f, 1.0f), 5e-3f)
            << "pixel " << x << "," << y;
    }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(checked, hits / 2);
  EXPECT_TRUE(centreChecked);
}

TEST(Mirror, SphereShowsTheCubeMap) { checkMirror(true); }
TEST(Mirror, SphereShowsTheProceduralEnvironment) { checkMirror(false); }

TEST(Mirror, MissingEnvironmentIsARenderError) {
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(compileAsset("models/tests/mirror_sphere.hf", p, &err)) << err;
  Scene s = loadSceneFile(assetPath("scenes/tests/mirror_sphere.scene"));
  s.environment = assetPath("env/no_such_folder");
  EXPECT_THROW(renderWith(p, s, false), RenderError);
}

}  // namespace
}  // namespace frep::cpu::test
