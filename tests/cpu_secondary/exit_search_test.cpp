// Every method finds the exit of a refracted ray: a glass sphere (transparency 1,
// ior 1.5, the mirror-sphere model) rendered with approx, analytic and interval in fast mode
// agrees with the reference mode pixel by pixel, and differs from the opaque sphere.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/cpu_methods/render_helpers.h"

namespace frep::cpu::test {
namespace {

TEST(ExitSearch, GlassSphereAgreesAcrossMethods) {
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(compileAsset("models/tests/mirror_sphere.hf", p, &err)) << err;
  Scene s = loadSceneFile(assetPath("scenes/tests/mirror_sphere.scene"));
  s.width = s.height = 40;
  s.material.reflectivity = 0;
  s.material.transparency = 1;
  s.refractionDepth = 1;
  s.reflectionDepth = 1;
  s.method.method = Method::Approx;
  const Frame ref = renderWith(p, s, true);
  Scene opaque = s;
  opaque.material.transparency = 0;
  const Frame solid = renderWith(p, opaque, false);
  long changed = 0;
  for (size_t i = 0; i < ref.pixels(); ++i)
    if (ref.hit[i] != 0.0f && std::fabs(ref.color[4 * i] - solid.color[4 * i]) > 0.05f) ++changed;
  EXPECT_GT(changed, 300);  // refraction really changes the picture
  for (Method m : {Method::Approx, Method::Analytic, Method::Interval}) {
    s.method.method = m;
    RenderInfo info;
    const Frame f = renderWith(p, s, false, &info);
    long hits = 0, off = 0;
    for (size_t i = 0; i < f.pixels(); ++i) {
      if (ref.hit[i] == 0.0f) continue;
      ++hits;
      float worst = 0;
      for (int k = 0; k < 3; ++k)
        worst = std::max(worst, std::fabs(f.color[4 * i + k] - ref.color[4 * i + k]));
      if (worst > 0.02f) ++off;
    }
    EXPECT_GT(hits, 400);
    EXPECT_LE(off, hits / 50) << info.methodUsed;  // checker edges may flip a few pixels
  }
}

}  // namespace
}  // namespace frep::cpu::test
