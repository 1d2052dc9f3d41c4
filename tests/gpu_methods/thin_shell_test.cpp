// The thin-shell scene (assets/models/tests/thin_shell.hf, wall 0.01, sign-search step 0.5):
// the approximate method misses the wall on most rays that cross it, the interval method hits
// every one of them, at the outer sphere's closed-form depth.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "frep/scene/camera.h"
#include "frep/scene/scene_file.h"
#include "gpu/gpu_renderer.h"
#include "hfc/compile.h"

namespace frep {
namespace {

TEST(GpuThinShell, ApproxMissesIntervalDoesNot) {
  std::string path = std::string(FREP_ASSETS_DIR) + "/models/tests/thin_shell.hf";
  std::string scenePath = std::string(FREP_ASSETS_DIR) + "/scenes/tests/thin_shell.scene";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not written yet";
  hfc::CompiledModel cm = hfc::compileFile(path);
  ASSERT_TRUE(cm.ok);
  Scene s = loadSceneFile(scenePath);
  s.width = s.height = 48;
  GpuOptions o;
  o.context = gpu::ContextKind::Egl;
  auto r = makeGpuRenderer(cm.program, path, o);
  RenderInfo info;
  s.method.method = Method::Approx;
  Frame a = r->render(s, info);
  s.method.method = Method::Interval;
  Frame b = r->render(s, info);
  ASSERT_EQ(info.methodUsed, "interval");
  EXPECT_EQ(info.stackOverflows, 0);

  CameraFrame cf = cameraFrame(s);
  int crossing = 0, approxHits = 0, intervalHits = 0, intervalClose = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      size_t i = static_cast<size_t>(y) * s.width + x;
      Vec3 d = primaryDirection(cf, x, y, s.width, s.height);
      // outer sphere r = 3 at the origin: |e + t d|^2 = 9
      double b2 = dot(cf.eye, d), c = dot(cf.eye, cf.eye) - 9.0, disc = b2 * b2 - c;
      if (disc < 0.05) {  // misses (or grazes: skip the silhouette)
        if (disc < -0.05) {
          EXPECT_EQ(b.hit[i], 0.0f) << "pixel " << x << "," << y;
        }
        continue;
      }
      ++crossing;
      double t = -b2 - std::sqrt(disc);
      approxHits += a.hit[i] == 1.0f;
      intervalHits += b.hit[i] == 1.0f;
      intervalClose += b.hit[i] == 1.0f && std::fabs(b.depth[i] - t) < 1e-3;
    }
  ASSERT_GT(crossing, 300);
  EXPECT_LT(approxHits, crossing / 2) << "the coarse sign search should step over the wall";
  EXPECT_EQ(intervalHits, crossing);
  EXPECT_EQ(intervalClose, crossing);
}

}  // namespace
}  // namespace frep

namespace frep {
namespace {

// A stack too small to bisect down to the tolerance: every crossing ray runs the fallback
// search, which is counted (RenderInfo::stackOverflows) and still finds the wall.
TEST(GpuThinShell, FullIntervalStackIsCountedNotMissed) {
  std::string path = std::string(FREP_ASSETS_DIR) + "/models/tests/thin_shell.hf";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not written yet";
  hfc::CompiledModel cm = hfc::compileFile(path);
  ASSERT_TRUE(cm.ok);
  Scene s = loadSceneFile(std::string(FREP_ASSETS_DIR) + "/scenes/tests/thin_shell.scene");
  s.width = s.height = 24;
  s.method.method = Method::Interval;
  s.method.intervalStack = 3;
  s.method.step = 0.002f;  // the fallback's sign search, fine enough for the wall
  GpuOptions o;
  o.context = gpu::ContextKind::Egl;
  RenderInfo info;
  Frame f = makeGpuRenderer(cm.program, path, o)->render(s, info);
  CameraFrame cf = cameraFrame(s);
  int crossing = 0, hits = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      Vec3 d = primaryDirection(cf, x, y, s.width, s.height);
      double b2 = dot(cf.eye, d), disc = b2 * b2 - (dot(cf.eye, cf.eye) - 9.0);
      if (disc < 0.05) continue;
      ++crossing;
      hits += f.hit[static_cast<size_t>(y) * s.width + x] == 1.0f;
    }
  EXPECT_GT(info.stackOverflows, crossing / 2);
  EXPECT_EQ(hits, crossing);
}

}  // namespace
}  // namespace frep
