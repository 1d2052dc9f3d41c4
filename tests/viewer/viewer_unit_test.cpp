// The viewer's parts without a window: the script parser and its errors, the orbit camera,
// the adaptive scale, time, and saved scenes read back as the same scene.
#include <gtest/gtest.h>

#include <cmath>

#include "render/camera.h"
#include "render/scene_file.h"
#include "viewer/adaptive_scale.h"
#include "viewer/orbit_camera.h"
#include "viewer/script.h"
#include "viewer/snapshot.h"
#include "viewer/time_animation.h"

namespace frep::viewer {
namespace {

TEST(Script, ParsesEveryCommand) {
  Script s = parseScript(
      "# a session\norbit 30 -10\npan 0.1 0\nzoom 2\nset method interval\nset param 1, 2\n"
      "time 0.5\nwait 3\nwait-reload 5\nscreenshot out/a\nsave-scene v.scene\nbench 30\nquit\n"
      "compare side\ncompare diff\ncompare off\n",
      "s.txt");
  ASSERT_EQ(s.commands.size(), 15u);
  EXPECT_EQ(s.commands[0].op, ScriptOp::Orbit);
  EXPECT_EQ(s.commands[0].b, -10);
  EXPECT_EQ(s.commands[0].line, 2);
  EXPECT_EQ(s.commands[3].key, "method");
  EXPECT_EQ(s.commands[4].value, "1, 2");
  EXPECT_EQ(s.commands[8].value, "out/a");
  EXPECT_EQ(s.commands[10].a, 30);
  EXPECT_EQ(s.commands[11].op, ScriptOp::Quit);
  EXPECT_EQ(s.commands[12].op, ScriptOp::Compare);
  EXPECT_EQ(s.commands[12].a, 1);
  EXPECT_EQ(s.commands[13].a, 2);
  EXPECT_EQ(s.commands[14].a, 0);
}

TEST(Script, BadLinesNameFileAndLine) {
  const std::pair<const char*, const char*> cases[] = {
      {"orbit 1\n", "s.txt:1: orbit: expected 2 arguments, got 1"},
      {"\n\nspin 3\n", "s.txt:3: unknown command 'spin'"},
      {"zoom -1\n", "s.txt:1: zoom: the factor must be positive"},
      {"wait 2.5\n", "s.txt:1: wait: '2.5' is not a whole number"},
      {"set colour red\n", "s.txt:1: set colour: unknown key 'colour'"},
      {"set method sideways\n", "s.txt:1: set method: unknown method 'sideways'"},
      {"bench 0\n", "s.txt:1: bench:"},
      {"time soon\n", "s.txt:1: time: 'soon' is not a finite number"},
      {"compare on\n", "s.txt:1: compare: expected off, side or diff, got 'on'"},
  };
  for (const auto& [text, want] : cases) {
    try {
      parseScript(text, "s.txt");
      ADD_FAILURE() << text;
    } catch (const ScriptError& e) {
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    }
  }
}

TEST(OrbitCamera, KeepsTheSceneCameraUntilMovedAndOrbitsAboutTheTarget) {
  Scene s;
  s.camera.autoFrame = false;
  s.camera.eye = {1, 2, 9};
  s.camera.target = {1, 2, 0};
  OrbitCamera c(s);
  Scene a = s;
  c.apply(a);
  EXPECT_EQ(a.camera.eye, s.camera.eye);
  EXPECT_EQ(a.camera.target, s.camera.target);
  c.orbit(90, 0);
  EXPECT_NEAR(glm::length(c.eye() - c.target()), 9, 1e-4);
  EXPECT_NEAR(c.eye()[1], 2, 1e-4);  // about the up axis
  EXPECT_NEAR(std::fabs(c.eye()[0] - 1), 9, 1e-4);
  c.zoom(3);
  EXPECT_NEAR(glm::length(c.eye() - c.target()), 3, 1e-4);
  const Vec3 t = c.target();
  c.pan(0.5f, 0);
  EXPECT_GT(glm::length(c.target() - t), 0.1f);
  c.frame(Vec3(-1), Vec3(1));
  EXPECT_NEAR(glm::length(c.target()), 0, 1e-5);
}

TEST(OrbitCamera, AutoCameraGivesTheSameFrame) {
  Scene s;
  s.boxMin = {-1, -2, -3}, s.boxMax = {2, 1, 0};
  Scene e = s;
  OrbitCamera(s).apply(e);
  CameraFrame a = cameraFrame(s), b = cameraFrame(e);
  EXPECT_EQ(a.eye, b.eye);
  EXPECT_NEAR(glm::length(a.forward - b.forward), 0, 1e-6);
}

TEST(AdaptiveScale, ReducesWhileMovingAndIsFullWhenIdle) {
  AdaptiveScale s(33, 150);
  EXPECT_EQ(s.next(0), 1.0);  // nothing learnt yet
  s.frameDone(1.0, 132);      // a full frame takes 4 targets: half the scale
  EXPECT_LT(s.next(10), 1.0);
  EXPECT_GE(s.next(10), AdaptiveScale::kMinScale);
  EXPECT_EQ(s.next(10), 0.5);
  EXPECT_EQ(s.next(200), 1.0);
  AdaptiveScale slow(33, 150);  // 100 targets: past 1/8 (64 targets), the floor of 1/16
  slow.frameDone(1.0, 3300);
  EXPECT_EQ(slow.next(0), 0.0625);
  AdaptiveScale heavy(33, 150);  // 40 targets: sqrt(1/40) = 0.158, down to the eighth
  heavy.frameDone(1.0, 1320);
  EXPECT_EQ(heavy.next(0), 0.125);
  AdaptiveScale fast(33, 150);
  fast.frameDone(1.0, 5);
  EXPECT_EQ(fast.next(0), 1.0);
}

TEST(TimeAnimation, LoopsAndBounces) {
  TimeAnimation t;
  t.lo = 0, t.hi = 1, t.speed = 0.5, t.playing = true;
  t.advance(1.5);
  EXPECT_NEAR(t.value, 0.75, 1e-9);
  t.advance(1.0);  // 1.25 wraps to 0.25
  EXPECT_NEAR(t.value, 0.25, 1e-9);
  std::vector<double> p;
  t.param = 2;
  t.apply(p);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR(p[1], 0.25, 1e-9);
  t.loop = false, t.value = 0.9;
  t.advance(0.4);
  EXPECT_EQ(t.direction, -1);
}

TEST(SavedScene, ReadsBackAsTheSameScene) {
  Scene s;
  s.camera.autoFrame = false;
  s.camera.eye = {0.1f, 1.0f / 3, 7.77777f};
  s.camera.target = {1e-3f, -2, 0.5f};
  s.boxMin = {-1.1f, -2.2f, -3.3f};
  s.params = {0.1, 1.0 / 7};
  s.paramRanges = {{1, -2, 2}};
  s.method.method = Method::Interval;
  s.method.step = 0.0123f;
  s.material.color = {0.1f, 0.2f, 0.3f};
  s.shadows = true;
  s.lights = {Light{{1, 2, 3}, {1, 0.5f, 0.5f}}, Light{{-1, 5, 2}, {1, 1, 1}}};
  Scene r = parseScene(sceneText(s, {"material.ior = 2"}), "saved.scene");  // written keys win
  EXPECT_EQ(r.camera.eye, s.camera.eye);
  EXPECT_EQ(r.camera.target, s.camera.target);
  EXPECT_FALSE(r.camera.autoFrame);
  EXPECT_EQ(r.boxMin, s.boxMin);
  EXPECT_EQ(r.params, s.params);
  ASSERT_EQ(r.paramRanges.size(), 1u);
  EXPECT_EQ(r.paramRanges[0].hi, 2);
  EXPECT_EQ(r.method.method, Method::Interval);
  EXPECT_EQ(r.method.step, s.method.step);
  EXPECT_EQ(r.material.color, s.material.color);
  EXPECT_TRUE(r.shadows);
  EXPECT_EQ(r.material.ior, s.material.ior);
  ASSERT_EQ(r.lights.size(), 2u);
  EXPECT_EQ(r.lights[1].position, s.lights[1].position);
  EXPECT_EQ(unwrittenLines("# c\nnew.key = off # x\nsize = 3x3\n"),
            std::vector<std::string>{"new.key = off"});
}

TEST(SceneFile, ParamRangeKey) {
  Scene s = parseScene("param.range = 2 -1 3\nparam.range = 2 0 1\n", "r.scene");
  ASSERT_EQ(s.paramRanges.size(), 1u);
  EXPECT_EQ(s.paramRanges[0].index, 2);
  EXPECT_EQ(s.paramRanges[0].lo, 0);
  EXPECT_THROW(parseScene("param.range = 1 3 2\n", "r.scene"), SceneError);
  EXPECT_THROW(parseScene("param.range = 0 1 2\n", "r.scene"), SceneError);
}

}  // namespace
}  // namespace frep::viewer
