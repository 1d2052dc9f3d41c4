// Known answers for the GPU secondary-ray passes, at 64x64 on llvmpipe: every pixel's colour is
// recomputed on the CPU from the closed-form geometry of the scene (plane, sphere, slab) with
// frep/scene's shading and environment, so a pass that put the shadow, the reflection or the
// refraction in the wrong place fails here.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <set>

#include "frep/scene/camera.h"
#include "frep/scene/environment.h"
#include "frep/scene/scene_file.h"
#include "frep/scene/shading.h"
#include "gpu/gpu_renderer.h"
#include "hfc/compile.h"

namespace frep {
namespace {

std::unique_ptr<Renderer> rendererFor(const std::string& source) {
  hfc::CompiledModel cm = hfc::compileSource(source, "test.hf");
  EXPECT_TRUE(cm.ok) << (cm.diagnostics.empty() ? "" : hfc::formatDiagnostic(cm.diagnostics[0]));
  GpuOptions o;
  o.context = gpu::ContextKind::Egl;
  return makeGpuRenderer(cm.program, "test.hf", o);
}

Scene baseScene(Vec3 eye, Vec3 target, float box, Method method) {
  Scene s;
  s.width = s.height = 64;
  s.camera.autoFrame = false;
  s.camera.eye = eye;
  s.camera.target = target;
  s.boxMin = {-box, -box, -box};
  s.boxMax = {box, box, box};
  s.method.step = 0.02f;
  s.method.method = method;
  return s;
}

Vec3 reflectv(Vec3 d, Vec3 n) { return sub(d, scale(n, 2 * dot(d, n))); }
// GLSL refract.
Vec3 refractv(Vec3 i, Vec3 n, float eta) {
  float c = dot(n, i), k = 1 - eta * eta * (1 - c * c);
  if (k < 0) return {0, 0, 0};
  return sub(scale(i, eta), scale(n, eta * c + std::sqrt(k)));
}
float maxDiff(const Frame& f, size_t i, Vec3 c) {
  float m = 0;
  for (int k = 0; k < 3; ++k) m = std::max(m, std::fabs(f.color[4 * i + k] - c[k]));
  return m;
}

// Visits every pixel with its primary ray (eye, d).
void forPixels(const Scene& s, const std::function<void(size_t, Vec3)>& fn) {
  CameraFrame cf = cameraFrame(s);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      fn(static_cast<size_t>(y) * s.width + x, primaryDirection(cf, x, y, s.width, s.height));
}

// A sphere of radius 1 at (0, 1.5, 0) over a floor (top face y = 0), the light straight above:
// floor points whose segment to the light passes through the sphere get only the ambient term.
// Each scene runs with every root-search method (the scenes are CSGs of quadrics and planes, so
// the analytic method applies): the secondary passes search with the scene's method, the slab's
// exit search included.
class GpuSecondary : public testing::TestWithParam<Method> {};

TEST_P(GpuSecondary, SphereShadowOnPlaneInTheRightPlace) {
  auto r = rendererFor(
      "m(x[3], a[1]) { array c[3], v[3]; c = [0, 1.5, 0]; v = [-5, -1, -5];\n"
      "  m = hfSphere(x, c, 1) | hfBlock(x, v, 10, 1, 10); }\n");
  Scene s = baseScene({0, 6, 7}, {0, 0, 0}, 5.5f, GetParam());
  s.lights = {Light{{0, 20, 0}, {1, 1, 1}}};
  s.shadows = true;
  RenderInfo info;
  Frame f = r->render(s, info);
  int shadowed = 0, lit = 0, bad = 0;
  const Vec3 c{0, 1.5f, 0}, L = s.lights[0].position;
  forPixels(s, [&](size_t i, Vec3 d) {
    if (f.hit[i] != 1.0f) return;
    Vec3 p = addv(s.camera.eye, scale(d, f.depth[i]));
    if (std::fabs(p[1]) > 1e-3f || std::fabs(p[0]) > 4.9f || std::fabs(p[2]) > 4.9f) return;  // floor top only
    // distance from the sphere's centre to the segment p -> L
    Vec3 seg = sub(L, p);
    float u = std::clamp(dot(sub(c, p), seg) / dot(seg, seg), 0.0f, 1.0f);
    Vec3 near = addv(p, scale(seg, u));
    float dist = std::sqrt(dot(sub(c, near), sub(c, near)));
    if (std::fabs(dist - 1.0f) < 0.03f) return;  // the shadow's edge
    bool blocked = dist < 1.0f;
    bool flags[1] = {blocked};
    Vec3 want = shadeBlinnPhong(s, p, {0, 1, 0}, d, s.material.color, flags);
    (blocked ? shadowed : lit)++;
    if (maxDiff(f, i, want) > 2e-3f) ++bad;
  });
  EXPECT_GT(shadowed, 30);
  EXPECT_GT(lit, 300);
  EXPECT_EQ(bad, 0) << "of " << shadowed << " shadowed and " << lit << " lit floor pixels";
}

// A perfect mirror sphere (radius 2) alone: every hit pixel is the procedural environment in
// the reflected direction (kl = 0, kr = 1).
TEST_P(GpuSecondary, MirrorSphereShowsTheEnvironment) {
  auto r = rendererFor("m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; m = hfSphere(x, c, 2); }\n");
  Scene s = baseScene({0, 1, 8}, {0, 0, 0}, 2.5f, GetParam());
  s.material.reflectivity = 1.0f;
  s.reflectionDepth = 1;
  RenderInfo info;
  Frame f = r->render(s, info);
  int hits = 0, bad = 0, ground = 0;
  forPixels(s, [&](size_t i, Vec3 d) {
    if (f.hit[i] != 1.0f) return;
    ++hits;
    Vec3 p = addv(s.camera.eye, scale(d, f.depth[i]));
    Vec3 n = normalize(p);
    Vec3 rr = reflectv(d, n);
    Vec3 want = proceduralEnvironment(rr);
    ground += rr[1] < -0.1f;
    if (maxDiff(f, i, want) > 0.02f) ++bad;
  });
  EXPECT_GT(hits, 500);
  EXPECT_GT(ground, 100);  // the checkered ground shows in the lower half
  // a normal off by float noise can flip a checker tile at its edge
  EXPECT_LT(bad, hits / 50) << bad << " of " << hits;
}

// The same mirror in the textured box (assets/env/box, six checkered faces): every hit pixel
// is frep::environmentColor of the loaded cube map in the reflected direction (face choice and
// bilinear filter as on the CPU).
TEST_P(GpuSecondary, MirrorSphereShowsTheCubeMap) {
  std::string env = std::string(FREP_ASSETS_DIR) + "/env/box";
  if (!std::filesystem::exists(env + "/px.png")) GTEST_SKIP() << env << " missing";
  EnvironmentMap map = loadEnvironmentMap(env);
  ASSERT_FALSE(map.empty());
  auto r = rendererFor("m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; m = hfSphere(x, c, 2); }\n");
  Scene s = baseScene({0, 1, 8}, {0, 0, 0}, 2.5f, GetParam());
  s.material.reflectivity = 1.0f;
  s.reflectionDepth = 1;
  s.environment = env;
  RenderInfo info;
  Frame f = r->render(s, info);
  int hits = 0, bad = 0;
  std::set<int> faces;
  forPixels(s, [&](size_t i, Vec3 d) {
    if (f.hit[i] != 1.0f) return;
    ++hits;
    Vec3 p = addv(s.camera.eye, scale(d, f.depth[i]));
    Vec3 rr = reflectv(d, normalize(p));
    float u, v;
    faces.insert(cubeFace(rr, u, v));
    if (maxDiff(f, i, environmentColor(map, rr)) > 0.02f) ++bad;
  });
  EXPECT_GT(hits, 500);
  EXPECT_GE(faces.size(), 5u);  // a mirror sphere sees all but the face behind it
  EXPECT_LT(bad, hits / 50) << bad << " of " << hits;
}

// A glass slab |z| <= 0.5 in front of a wall (z in [-3, -2.5]) that exists only for x >= 0,
// seen at an angle: the wall's edge seen through the slab moves by the lateral shift Snell's
// law gives (ior 1.5). Expected colour: F local(slab) + (1 - F) refracted, where the refracted
// ray leaves parallel to d, displaced, and shows the wall's shading or the environment.
TEST_P(GpuSecondary, GlassSlabDisplacesTheWallEdgeBySnell) {
  auto r = rendererFor(
      "m(x[3], a[1]) { array v[3], w[3]; v = [-4, -4, -0.5]; w = [0, -4, -3];\n"
      "  m = hfBlock(x, v, 8, 8, 1) | hfBlock(x, w, 4, 8, 0.5); }\n");
  Scene s = baseScene({7, 0.5f, 7}, {0, 0, -1}, 4.5f, GetParam());
  s.material.transparency = 1.0f;
  s.material.ior = 1.5f;
  s.refractionDepth = 1;
  s.lights = {Light{{2, 5, 10}, {1, 1, 1}}};
  RenderInfo info;
  Frame f = r->render(s, info);
  const float eps = std::max(10.0f * s.method.tolerance, 1e-3f);
  int checked = 0, bad = 0, moved = 0;
  forPixels(s, [&](size_t i, Vec3 d) {
    if (f.hit[i] != 1.0f) return;
    Vec3 p = addv(s.camera.eye, scale(d, f.depth[i]));
    if (std::fabs(p[2] - 0.5f) > 1e-3f || std::fabs(p[0]) > 3.8f || std::fabs(p[1]) > 3.8f) return;
    Vec3 n{0, 0, 1};
    Vec3 t1 = refractv(d, n, 1 / 1.5f);
    Vec3 e = addv(p, scale(n, -eps));
    Vec3 q = addv(e, scale(t1, (-0.5f - e[2]) / t1[2]));  // exit face z = -0.5
    Vec3 t2 = refractv(t1, {0, 0, 1}, 1.5f);
    Vec3 o = addv(q, {0, 0, -eps});
    float tw = (-2.5f - o[2]) / t2[2];
    Vec3 w = addv(o, scale(t2, tw));
    float straightX = s.camera.eye[0] + d[0] * (-2.5f - s.camera.eye[2]) / d[2];
    if (std::fabs(w[0]) < 0.03f || std::fabs(w[1]) > 3.9f || std::fabs(q[0]) > 3.9f) return;
    bool wall = w[0] > 0 && w[0] < 4 && std::fabs(w[1]) < 4;
    Vec3 refracted = wall ? shadeBlinnPhong(s, w, {0, 0, 1}, t2, s.material.color)
                          : proceduralEnvironment(t2);
    Vec3 local = shadeBlinnPhong(s, p, n, d, s.material.color);
    float f0 = 0.04f, c = std::clamp(-dot(d, n), 0.0f, 1.0f);
    float F = f0 + (1 - f0) * std::pow(1 - c, 5.0f);
    Vec3 want = addv(scale(local, F), scale(refracted, 1 - F));
    for (auto& v : want) v = std::clamp(v, 0.0f, 1.0f);
    ++checked;
    moved += wall != (straightX > 0);  // pixels where the displacement decides what shows
    if (maxDiff(f, i, want) > 0.01f) ++bad;
  });
  EXPECT_GT(checked, 500);
  EXPECT_GT(moved, 20);
  EXPECT_LT(bad, checked / 100 + 1) << bad << " of " << checked;
}

INSTANTIATE_TEST_SUITE_P(Methods, GpuSecondary,
                         testing::Values(Method::Approx, Method::Analytic, Method::Interval),
                         [](const testing::TestParamInfo<Method>& i) {
                           return std::string(methodName(i.param));
                         });

}  // namespace
}  // namespace frep
