// A mirror sphere shows the environment on every backend: with reflectivity 1 every pixel's
// colour is environmentColor of the reflected direction, computed here from the closed-form
// sphere hit, for the cube map of assets/env/box (six checkered faces) and for the procedural
// default, on the scene file's view and, with every root-search method, on a closer one; a
// missing environment is a render error.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "image/environment_loader.h"
#include "render/camera.h"
#include "render/environment.h"
#include "tests/renderer/assets.h"
#include "tests/renderer/backend.h"
#include "tests/renderer/optics.h"

namespace frep::test {
namespace {

class Mirror : public BackendTest {
 protected:
  // assets/scenes/tests/mirror_sphere.scene (a sphere r = 3), with its cube map or the
  // procedural environment.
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
    const Frame f = render(p, s, nullptr, assetPath("models/tests/mirror_sphere.hf"));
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
        const Vec3 r{static_cast<float>(d[0] - 2 * dn * n[0]),
                     static_cast<float>(d[1] - 2 * dn * n[1]),
                     static_cast<float>(d[2] - 2 * dn * n[2])};
        const Vec3 want = environmentColor(env, r);
        // skip directions where the environment changes fast (checker edges, face seams)
        bool smooth = true;
        for (Vec3 e : {Vec3{2e-3f, 0, 0}, Vec3{0, 2e-3f, 0}, Vec3{0, 0, 2e-3f}}) {
          const Vec3 w2 = environmentColor(env, safeNormalize(r + e));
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
};

TEST_P(Mirror, SphereShowsTheCubeMap) { checkMirror(true); }
TEST_P(Mirror, SphereShowsTheProceduralEnvironment) { checkMirror(false); }

TEST_P(Mirror, MissingEnvironmentIsARenderError) {
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(compileAsset("models/tests/mirror_sphere.hf", p, &err)) << err;
  Scene s = loadSceneFile(assetPath("scenes/tests/mirror_sphere.scene"));
  s.environment = assetPath("env/no_such_folder");
  EXPECT_THROW(render(p, s), RenderError);
}

FREP_INSTANTIATE_FOR_BACKENDS(Mirror);

// A perfect mirror sphere (radius 2) alone, closer, with each method.
class MirrorPerMethod : public BackendCaseTest<Method> {
 protected:
  void SetUp() override {
    BackendCaseTest<Method>::SetUp();
    std::string err;
    ASSERT_TRUE(compileText("m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; m = hfSphere(x, c, 2); }\n",
                            program_, &err))
        << err;
    scene_ = secondaryScene({0, 1, 8}, {0, 0, 0}, 2.5f, testCase());
    scene_.material.reflectivity = 1.0f;
    scene_.reflectionDepth = 1;
  }
  hfc::Program program_;
  Scene scene_;
};

// Every hit pixel is the procedural environment in the reflected direction (kl = 0, kr = 1).
TEST_P(MirrorPerMethod, SphereShowsTheEnvironment) {
  const Scene& s = scene_;
  const Frame f = render(program_, s);
  int hits = 0, bad = 0, ground = 0;
  forPixels(s, [&](size_t i, Vec3 d) {
    if (f.hit[i] != 1.0f) return;
    ++hits;
    Vec3 q = s.camera.eye + d * f.depth[i];
    Vec3 rr = reflectv(d, safeNormalize(q));
    Vec3 want = proceduralEnvironment(rr);
    ground += rr[1] < -0.1f;
    if (maxDiff(f, i, want) > 0.02f) ++bad;
  });
  EXPECT_GT(hits, 500);
  EXPECT_GT(ground, 100);  // the checkered ground shows in the lower half
  // a normal off by float noise can flip a checker tile at its edge
  EXPECT_LT(bad, hits / 50) << bad << " of " << hits;
}

// In the textured box (assets/env/box): every hit pixel is frep::environmentColor of the loaded
// cube map in the reflected direction (face choice and bilinear filter as in render/).
TEST_P(MirrorPerMethod, SphereShowsTheCubeMap) {
  const std::string env = assetPath("env/box");
  ASSERT_TRUE(std::filesystem::exists(env + "/px.png")) << env << "/px.png is missing";
  EnvironmentMap map = loadEnvironmentMap(env);
  ASSERT_FALSE(map.empty());
  Scene s = scene_;
  s.environment = env;
  const Frame f = render(program_, s);
  int hits = 0, bad = 0;
  std::set<int> faces;
  forPixels(s, [&](size_t i, Vec3 d) {
    if (f.hit[i] != 1.0f) return;
    ++hits;
    Vec3 q = s.camera.eye + d * f.depth[i];
    Vec3 rr = reflectv(d, safeNormalize(q));
    float u, v;
    faces.insert(cubeFace(rr, u, v));
    if (maxDiff(f, i, environmentColor(map, rr)) > 0.02f) ++bad;
  });
  EXPECT_GT(hits, 500);
  EXPECT_GE(faces.size(), 5u);  // a mirror sphere sees all but the face behind it
  EXPECT_LT(bad, hits / 50) << bad << " of " << hits;
}

FREP_INSTANTIATE_FOR_BACKENDS_AND_CASES(MirrorPerMethod,
                                        testing::Values(Method::Approx, Method::Analytic,
                                                        Method::Interval),
                                        methodCaseName);

}  // namespace
}  // namespace frep::test
