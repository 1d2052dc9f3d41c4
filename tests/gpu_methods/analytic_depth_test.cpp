// The GPU analytic method (root_analytic.glsl, float) against the closed form in double
// (hfc::analyticIntersect<double>, itself checked to 1e-6 in tests/methods): depth to 1e-4
// relative on every pixel both call a hit, on the scene's view and on grazing views of the
// torus (rays skimming the tube's top) and the cup (the rim), where float quartics go wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "frep/scene/camera.h"
#include "frep/scene/scene_file.h"
#include "gpu/gpu_renderer.h"
#include "hfc/compile.h"
#include "hfc/methods/analytic.h"

namespace frep {
namespace {

struct View {
  bool custom = false;
  Vec3 eye, target;
};

void expectClosedForm(const std::string& name, const View& view = {}) {
  std::string path = std::string(FREP_ASSETS_DIR) + "/models/" + name + ".hf";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not written yet";
  hfc::CompiledModel cm = hfc::compileFile(path);
  ASSERT_TRUE(cm.ok);
  Scene s;
  std::string sceneFile = findSceneFor(path);
  if (!sceneFile.empty()) s = loadSceneFile(sceneFile);
  s.width = s.height = 48;
  s.method.method = Method::Analytic;
  if (view.custom) {
    s.camera.autoFrame = false;
    s.camera.eye = view.eye;
    s.camera.target = view.target;
  }
  GpuOptions o;
  o.context = gpu::ContextKind::Egl;
  auto r = makeGpuRenderer(cm.program, path, o);
  RenderInfo info;
  Frame f = r->render(s, info);
  ASSERT_EQ(info.methodUsed, "analytic") << info.methodReason;

  std::vector<double> params(std::max<size_t>(cm.program.aDim, 1), 0.0);
  auto rec = hfc::recogniseAnalytic(cm.program, params);
  ASSERT_TRUE(rec.model) << rec.reason;
  CameraFrame cf = cameraFrame(s);
  int both = 0, bad = 0, disagree = 0;
  double worst = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      size_t i = static_cast<size_t>(y) * s.width + x;
      Vec3 d = primaryDirection(cf, x, y, s.width, s.height);
      float t0, t1;
      bool inBox = clipToBox(cf.eye, d, s.boxMin, s.boxMax, t0, t1);
      hfc::AnalyticHit h;
      if (inBox) {
        double od[3] = {cf.eye[0], cf.eye[1], cf.eye[2]}, dd[3] = {d[0], d[1], d[2]};
        h = hfc::analyticIntersect<double>(*rec.model, od, dd, double(t0), double(t1));
      }
      bool gpuHit = f.hit[i] == 1.0f;
      if (gpuHit != h.hit) {
        ++disagree;  // a silhouette ray within float rounding of tangent
        continue;
      }
      if (!h.hit) continue;
      ++both;
      double rel = std::fabs(f.depth[i] - h.t) / std::max(h.t, 1e-6);
      worst = std::max(worst, rel);
      if (rel > 1e-4) ++bad;
    }
  EXPECT_GT(both, 100) << name;
  EXPECT_EQ(bad, 0) << name << ": worst relative depth error " << worst;
  EXPECT_LE(disagree, s.width * s.height / 200) << name << ": hit/miss disagreements";
  testing::Test::RecordProperty(name + "_worst_rel", std::to_string(worst));
}

TEST(GpuAnalyticDepth, Sphere) { expectClosedForm("sphere"); }
TEST(GpuAnalyticDepth, Ellipsoid) { expectClosedForm("ellipsoid"); }
TEST(GpuAnalyticDepth, Torus) { expectClosedForm("torus"); }
TEST(GpuAnalyticDepth, Cup) { expectClosedForm("cup"); }
// Level with the top of the torus tube (y = 1.5): rays skim it.
TEST(GpuAnalyticDepth, TorusGrazing) { expectClosedForm("torus", {true, {0, 1.45f, 22}, {0, 1.45f, 0}}); }
// Level with the cup's rim (bowl sphere centre y = 3.5): rays skim the rim and the bowl's top.
TEST(GpuAnalyticDepth, CupGrazing) { expectClosedForm("cup", {true, {0, 3.45f, 24}, {0, 3.4f, 0}}); }

}  // namespace
}  // namespace frep
