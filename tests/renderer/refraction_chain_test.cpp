// The refraction chain (refraction_depth >= 2) against a closed-form answer, on every backend
// with every root-search method: two glass slabs, one behind the other, seen nearly head-on.
// Depth 1: the ray through the front slab shows the back slab's local shading. Depth 2: it
// also goes through the back slab, which then shows (1 - transparency) of its local shading
// and transparency times the environment behind it.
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

// Slab A: |z| <= 0.5; slab B: z in [-2.5, -1.5]; both |x|, |y| <= 4.
const char* kTwoSlabs =
    "m(x[3], a[1]) { array v[3], w[3]; v = [-4, -4, -0.5]; w = [-4, -4, -2.5];\n"
    "  m = hfBlock(x, v, 8, 8, 1) | hfBlock(x, w, 8, 8, 1); }\n";

// Through a slab between z = front and z = front - 1 (outward normals +z and -z), entering
// at p along d: where the ray leaves and its direction.
void throughSlab(Vec3 p, Vec3 d, float eps, Vec3& out, Vec3& dir) {
  Vec3 t1 = refractv(d, {0, 0, 1}, 1 / 1.5f);
  Vec3 e = p + Vec3{0, 0, -eps};
  Vec3 q = e + t1 * ((p[2] - 1 - e[2]) / t1[2]);
  dir = safeNormalize(refractv(t1, {0, 0, 1}, 1.5f));
  out = q + Vec3{0, 0, -eps};
}

Scene twoSlabScene(Method method, int depth) {
  Scene s;
  s.width = s.height = 48;
  s.camera.autoFrame = false;
  s.camera.eye = {1.0f, 0.5f, 9};
  s.camera.target = {0, 0, -1};
  s.camera.fovDeg = 30;
  s.boxMin = {-4.5f, -4.5f, -4.5f};
  s.boxMax = {4.5f, 4.5f, 4.5f};
  s.method.step = 0.02f;
  s.method.method = method;
  s.material.transparency = 0.6f;
  s.material.ior = 1.5f;
  s.refractionDepth = depth;
  s.lights = {Light{{2, 5, 10}, {1, 1, 1}}};
  return s;
}

// The expected colour of each front-face pixel at refraction depths 1 and 2 (false where the
// path runs near an edge of the slabs).
bool expected(const Scene& s, Vec3 d, float depth, Vec3& want1, Vec3& want2) {
  const float eps = std::max(10.0f * s.method.tolerance, 1e-3f);
  const Material& m = s.material;
  Vec3 p = s.camera.eye + d * depth;
  if (std::fabs(p[2] - 0.5f) > 1e-3f) return false;
  Vec3 q, t2;
  throughSlab(p, d, eps, q, t2);
  Vec3 b = q + t2 * ((-1.5f - q[2]) / t2[2]);  // the back slab's front face
  Vec3 q2, t3;
  throughSlab(b, t2, eps, q2, t3);
  for (Vec3 v : {p, q, b, q2})
    if (std::fabs(v[0]) > 3.7f || std::fabs(v[1]) > 3.7f) return false;
  const Vec3 n{0, 0, 1};
  Vec3 local = shadeBlinnPhong(s, p, n, d, m.color);
  Vec3 back = shadeBlinnPhong(s, b, n, t2, m.color);
  Vec3 behind = proceduralEnvironment(t3);
  float F = schlick(d, n);
  float kl = 1 - m.transparency, kr = m.transparency * F, kt = m.transparency * (1 - F);
  Vec3 chain2 = back * (1 - m.transparency) + behind * m.transparency;
  want1 = glm::clamp(local * (kl + kr) + back * kt, 0.0f, 1.0f);
  want2 = glm::clamp(local * (kl + kr) + chain2 * kt, 0.0f, 1.0f);
  return true;
}

class RefractionChain : public BackendCaseTest<Method> {};

TEST_P(RefractionChain, MatchesTheClosedForm) {
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(compileText(kTwoSlabs, p, &err)) << err;
  auto r = renderer(p, "two_slabs.hf");
  for (int depth : {1, 2}) {
    Scene s = twoSlabScene(testCase(), depth);
    RenderInfo info;
    const Frame f = r->render(s, info);
    const CameraFrame cf = cameraFrame(s);
    int checked = 0, bad = 0, distinct = 0;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        const size_t i = static_cast<size_t>(y) * s.width + x;
        if (f.hit[i] != 1.0f) continue;
        Vec3 w1, w2;
        if (!expected(s, primaryDirection(cf, x, y, s.width, s.height), f.depth[i], w1, w2))
          continue;
        ++checked;
        distinct += maxDiff(f, i, depth == 1 ? w2 : w1) > 0.05f;
        if (maxDiff(f, i, depth == 1 ? w1 : w2) > 0.01f) ++bad;
      }
    EXPECT_GT(checked, 400) << "depth " << depth;
    EXPECT_GT(distinct, checked / 2) << "depth " << depth << ": the two depths look alike";
    EXPECT_LT(bad, checked / 100 + 1) << "depth " << depth << ": " << bad << " of " << checked;
  }
}

FREP_INSTANTIATE_FOR_BACKENDS_AND_CASES(RefractionChain,
                                        testing::Values(Method::Approx, Method::Analytic,
                                                        Method::Interval),
                                        methodCaseName);

}  // namespace
}  // namespace frep::test
