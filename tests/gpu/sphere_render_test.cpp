// The GPU pass chain on a hand-written GLSL sphere, what only the GPU backend has: the device
// line naming the context, tiling invariance, EGL vs OSMesa, the EGL device path, the loop-cap
// flag (what every backend must do with a sphere is in tests/renderer/sphere_render_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gpu/gpu_renderer.h"
#include "tests/gpu/sphere_glsl.h"

namespace frep::gpu {
namespace {

Scene sphereScene(int size = 32) {
  Scene s;
  s.width = s.height = size;
  s.params = {6.0, 2.5};
  return s;
}

Frame renderWith(const hfc::GlslModel& m, const Scene& s, const std::string& context = "egl",
                 int tile = 128, RenderInfo* infoOut = nullptr) {
  GpuOptions o;
  o.context = parseContextKind(context);
  o.tileSize = tile;
  auto r = makeGpuRendererFromGlsl(m, o);
  RenderInfo info;
  Frame f = r->render(s, info);
  if (infoOut) *infoOut = info;
  return f;
}

void expectMatchesClosedForm(const Frame& f, const Scene& s, float normalTol) {
  int hits = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      size_t i = static_cast<size_t>(y) * s.width + x;
      float t = 0, disc = 0;
      Vec3 n{};
      bool hit = test::sphereHit(s, 6.0f, 2.5f, x, y, &t, &n, &disc);
      if (std::fabs(disc) < 0.05f) continue;  // grazing rays: the sign search may step over
      ASSERT_EQ(f.hit[i] == 1.0f, hit) << "pixel " << x << "," << y;
      if (!hit) {
        EXPECT_TRUE(std::isinf(f.depth[i]));
        continue;
      }
      ++hits;
      EXPECT_NEAR(f.depth[i], t, 1e-3f) << "pixel " << x << "," << y;
      for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(f.normal[3 * i + k], n[k], normalTol) << x << "," << y;
      EXPECT_GE(f.steps[i], 1.0f);
    }
  EXPECT_GT(hits, s.width * s.height / 40);
}

TEST(GpuSphere, DeviceLineNamesTheContext) {
  Scene s = sphereScene();
  RenderInfo info;
  Frame f = renderWith(test::sphereGlsl(), s, "egl", 128, &info);
  EXPECT_NE(info.device.find("egl"), std::string::npos) << info.device;
  expectMatchesClosedForm(f, s, 1e-3f);
}

TEST(GpuSphere, TilesDoNotChangeTheImage) {
  Scene s = sphereScene(40);
  Frame a = renderWith(test::sphereGlsl(), s, "egl", 0);
  Frame b = renderWith(test::sphereGlsl(), s, "egl", 16);
  EXPECT_EQ(a.color, b.color);
  EXPECT_EQ(a.hit, b.hit);
  EXPECT_EQ(a.steps, b.steps);
}

TEST(GpuSphere, EglAndOsmesaGiveTheSameImage) {
  Scene s = sphereScene();
  Frame a = renderWith(test::sphereGlsl(true), s, "egl");
  Frame b = renderWith(test::sphereGlsl(true), s, "osmesa");
  ASSERT_EQ(a.color.size(), b.color.size());
  for (size_t i = 0; i < a.color.size(); ++i) ASSERT_NEAR(a.color[i], b.color[i], 1e-5f) << i;
  EXPECT_EQ(a.hit, b.hit);
  for (size_t i = 0; i < a.pixels(); ++i)
    if (a.hit[i] == 1.0f) {
      ASSERT_NEAR(a.depth[i], b.depth[i], 1e-5f);
    }
}

TEST(GpuSphere, EglDeviceRenders) {
  Scene s = sphereScene(16);
  Frame f = renderWith(test::sphereGlsl(), s, "egl-device");
  expectMatchesClosedForm(f, s, 1e-3f);
}

TEST(GpuSphere, LoopCapHitsAreCounted) {
  Scene s = sphereScene(16);
  GpuOptions o;
  o.context = gpu::ContextKind::Egl;
  RenderInfo info;
  Frame plain = makeGpuRendererFromGlsl(test::sphereGlsl(), o)->render(s, info);
  EXPECT_EQ(info.loopCapHits, 0);
  hfc::GlslModel m = test::sphereGlsl();
  m.code.replace(m.code.find("  vec3 q = p"), 0, "  hf_loop_cap_hit = true;\n");
  m.lineMap.push_back(2);
  Frame capped = makeGpuRendererFromGlsl(m, o)->render(s, info);
  // Every ray that enters the box evaluates the model once at least.
  long inBox = 0;
  CameraFrame cf = cameraFrame(s);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      float t0, t1;
      inBox += clipToBox(cf.eye, primaryDirection(cf, x, y, s.width, s.height), s.boxMin, s.boxMax,
                         t0, t1);
    }
  EXPECT_GT(inBox, 0);
  EXPECT_EQ(info.loopCapHits, inBox);
  // A ray ends as a miss at its first capped sample (docs/ray_methods.md).
  EXPECT_GT(std::count(plain.hit.begin(), plain.hit.end(), 1.f), 0);
  EXPECT_EQ(std::count(capped.hit.begin(), capped.hit.end(), 1.f), 0);
}

}  // namespace
}  // namespace frep::gpu
