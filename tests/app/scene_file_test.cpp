// Scene files: every key, the defaults, and errors that name file and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "render/scene_file.h"

namespace frep {
namespace {

Scene parse(const std::string& text) { return parseScene(text, "test.scene"); }

std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SceneFile, EmptyTextKeepsEveryDefault) {
  Scene s = parse("# only a comment\n\n   \n");
  Scene d;
  EXPECT_TRUE(s.camera.autoFrame);
  EXPECT_EQ(s.boxMin, d.boxMin);
  EXPECT_EQ(s.boxMax, (Vec3{10, 10, 10}));
  EXPECT_EQ(s.width, 256);
  EXPECT_EQ(s.height, 256);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].position, d.lights[0].position);
  EXPECT_EQ(s.method.method, Method::Approx);
  EXPECT_EQ(s.method.step, d.method.step);
  EXPECT_FALSE(s.shadows);
  EXPECT_TRUE(s.params.empty());
}

TEST(SceneFile, EveryKey) {
  Scene s = parse(
      "camera.eye = 1 2 30   # trailing comment\n"
      "camera.target = 0 1 0\n"
      "camera.up = 0 0 1\n"
      "camera.fov = 35\n"
      "light = 10 20 30\n"
      "light = -5 6 7 0.5 0.25 2\n"
      "box.min = -1 -2 -3\n"
      "box.max = 4 5 6\n"
      "material.color = 0.1 0.2 0.3\n"
      "material.ambient = 0.2\n"
      "material.diffuse = 0.6\n"
      "material.specular = 0.3\n"
      "material.shininess = 64\n"
      "material.reflectivity = 0.25\n"
      "material.transparency = 0.5\n"
      "material.ior = 1.33\n"
      "method = interval\n"
      "method.step = 0.01\n"
      "method.tolerance = 1e-6\n"
      "method.max_steps = 999\n"
      "method.interval_stack = 48\n"
      "normals = central\n"
      "size = 320x200\n"
      "param = 0.5, 2 ,-3\n"
      "shadows\n"
      "reflection_depth = 1\n"
      "refraction_depth = 2\n"
      "environment = env/cube.png\n"
      "background = 0 0 0 1 1 1\n");
  EXPECT_FALSE(s.camera.autoFrame);
  EXPECT_EQ(s.camera.eye, (Vec3{1, 2, 30}));
  EXPECT_EQ(s.camera.target, (Vec3{0, 1, 0}));
  EXPECT_EQ(s.camera.up, (Vec3{0, 0, 1}));
  EXPECT_FLOAT_EQ(s.camera.fovDeg, 35);
  ASSERT_EQ(s.lights.size(), 2u);  // the first light line replaces the default light
  EXPECT_EQ(s.lights[0].position, (Vec3{10, 20, 30}));
  EXPECT_EQ(s.lights[0].color, (Vec3{1, 1, 1}));
  EXPECT_EQ(s.lights[1].position, (Vec3{-5, 6, 7}));
  EXPECT_EQ(s.lights[1].color, (Vec3{0.5f, 0.25f, 2}));
  EXPECT_EQ(s.boxMin, (Vec3{-1, -2, -3}));
  EXPECT_EQ(s.boxMax, (Vec3{4, 5, 6}));
  EXPECT_EQ(s.material.color, (Vec3{0.1f, 0.2f, 0.3f}));
  EXPECT_FLOAT_EQ(s.material.ambient, 0.2f);
  EXPECT_FLOAT_EQ(s.material.diffuse, 0.6f);
  EXPECT_FLOAT_EQ(s.material.specular, 0.3f);
  EXPECT_FLOAT_EQ(s.material.shininess, 64);
  EXPECT_FLOAT_EQ(s.material.reflectivity, 0.25f);
  EXPECT_FLOAT_EQ(s.material.transparency, 0.5f);
  EXPECT_FLOAT_EQ(s.material.ior, 1.33f);
  EXPECT_EQ(s.method.method, Method::Interval);
  EXPECT_FLOAT_EQ(s.method.step, 0.01f);
  EXPECT_FLOAT_EQ(s.method.tolerance, 1e-6f);
  EXPECT_EQ(s.method.maxSteps, 999);
  EXPECT_EQ(s.method.intervalStack, 48);
  EXPECT_EQ(s.method.normals, NormalMode::CentralDifference);
  EXPECT_EQ(s.width, 320);
  EXPECT_EQ(s.height, 200);
  EXPECT_EQ(s.params, (std::vector<double>{0.5, 2, -3}));
  EXPECT_TRUE(s.shadows);
  EXPECT_EQ(s.reflectionDepth, 1);
  EXPECT_EQ(s.refractionDepth, 2);
  EXPECT_EQ(s.environment, "env/cube.png");  // relative to the scene file's folder (none here)
  EXPECT_EQ(s.background, (Vec3{0, 0, 0}));
  EXPECT_EQ(s.backgroundTop, (Vec3{1, 1, 1}));
}

TEST(SceneFile, SmallForms) {
  EXPECT_FALSE(parse("shadows = off\n").shadows);
  EXPECT_TRUE(parse("shadows = on\n").shadows);
  Scene b = parse("background = 0.5 0.5 0.5\n");
  EXPECT_EQ(b.backgroundTop, b.background);  // one colour: a flat background
  EXPECT_EQ(parse("method = analytic\n").method.method, Method::Analytic);
  EXPECT_EQ(parse("method = auto\n").method.method, Method::Auto);
  EXPECT_EQ(parse("method = approx\nnormals = gradient\n").method.normals, NormalMode::Gradient);
  EXPECT_TRUE(parse("camera.fov = 20\n").camera.autoFrame);  // fov alone keeps auto framing
  EXPECT_TRUE(parse("camera.eye = 0 0 9\ncamera = auto\n").camera.autoFrame);
  EXPECT_EQ(parse("size = 8x8\nsize = 16x4\n").width, 16);  // a later line wins
}

TEST(SceneFile, EnvironmentIsRelativeToTheSceneFile) {
  Scene s = parseScene("environment = ../env/sky.png\n", "assets/scenes/cup.scene");
  EXPECT_EQ(s.environment, "assets/env/sky.png");
  s = parseScene("environment = /abs/sky.png\n", "assets/scenes/cup.scene");
  EXPECT_EQ(s.environment, "/abs/sky.png");
}

TEST(SceneFile, ErrorsNameFileAndLine) {
  EXPECT_EQ(errorOf("size = 64x64\nfoo = 1\n"), "test.scene:2: unknown key 'foo'");
  EXPECT_EQ(errorOf("\n\ncamera.fov = wide\n"),
            "test.scene:3: camera.fov: 'wide' is not a finite number");
  EXPECT_EQ(errorOf("size = 64\n"),
            "test.scene:1: size: expected a size WxH (e.g. 256x256), got '64'");
  EXPECT_EQ(errorOf("size = 0x64\n"), "test.scene:1: size: value 0 is out of range [1, 16384]");
  EXPECT_EQ(errorOf("method = fast\n"),
            "test.scene:1: method: unknown method 'fast' (expected approx|analytic|interval|auto)");
  EXPECT_EQ(errorOf("camera.eye = 1 2\n"),
            "test.scene:1: camera.eye: expected 3 numbers (x y z), got '1 2'");
  EXPECT_EQ(errorOf("camera.eye\n"), "test.scene:1: missing '=' after 'camera.eye'");
  EXPECT_EQ(errorOf("camera.eye =\n"), "test.scene:1: camera.eye: missing value");
  EXPECT_EQ(errorOf("= 3\n"), "test.scene:1: missing key before '='");
  EXPECT_EQ(errorOf("light = 1 2 3 4\n"),
            "test.scene:1: light: expected x y z [r g b], got '1 2 3 4'");
  EXPECT_EQ(errorOf("material.color = 1 0 2\n"),
            "test.scene:1: material.color: colour component 2 is out of range [0, 1]");
  EXPECT_EQ(errorOf("normals = sobel\n"),
            "test.scene:1: normals: expected gradient|central, got 'sobel'");
  EXPECT_EQ(errorOf("method.step = 0\n"),
            "test.scene:1: method.step: value 0 is out of range (0, 1e+06]");
  EXPECT_EQ(errorOf("method.max_steps = 2.5\n"),
            "test.scene:1: method.max_steps: '2.5' is not an integer");
  EXPECT_EQ(errorOf("shadows = maybe\n"), "test.scene:1: shadows: expected on|off, got 'maybe'");
  EXPECT_EQ(errorOf("param = 1,nan\n"), "test.scene:1: param: 'nan' is not a finite number");
  EXPECT_EQ(errorOf("camera = manual\n"), "test.scene:1: camera: expected 'auto', got 'manual'");
  EXPECT_EQ(errorOf("reflection_depth = -1\n"),
            "test.scene:1: reflection_depth: value -1 is out of range [0, 16]");
}

TEST(SceneFile, WholeSceneChecksNameTheLastGeometryLine) {
  EXPECT_EQ(errorOf("box.min = 0 0 0\nsize = 8x8\nbox.max = 1 -1 1\nmethod = approx\n"),
            "test.scene:3: box.min must be below box.max on every axis");
  EXPECT_EQ(errorOf("camera.eye = 0 10 0\ncamera.target = 0 0 0\n"),
            "test.scene:2: camera.up is parallel to the view direction");
  EXPECT_EQ(errorOf("camera.eye = 1 1 1\ncamera.target = 1 1 1\n"),
            "test.scene:2: camera.eye and camera.target coincide");
}

TEST(SceneFile, SettersAndNames) {
  Scene s;
  applySceneSetting(s, "size", "64x32");
  EXPECT_EQ(s.width, 64);
  EXPECT_EQ(s.height, 32);
  EXPECT_THROW(applySceneSetting(s, "nope", "1"), std::invalid_argument);
  for (Method m : {Method::Approx, Method::Analytic, Method::Interval, Method::Auto})
    EXPECT_EQ(parseMethodName(methodName(m)), m);
}

TEST(SceneFile, LoadAndFindBesideTheModel) {
  namespace fs = std::filesystem;
  fs::path root = fs::path(testing::TempDir()) / "frep_scene_find";
  fs::remove_all(root);
  fs::create_directories(root / "models");
  fs::create_directories(root / "scenes");
  std::ofstream(root / "models" / "a.hf") << "x";
  std::ofstream(root / "models" / "b.hf") << "x";
  std::ofstream(root / "models" / "c.hf") << "x";
  std::ofstream(root / "models" / "a.scene") << "size = 10x20\n";
  std::ofstream(root / "scenes" / "a.scene") << "size = 30x40\n";
  std::ofstream(root / "scenes" / "b.scene") << "size = 50x60\nbogus = 1\n";
  std::string a = findSceneFor((root / "models" / "a.hf").string());
  EXPECT_EQ(a, (root / "models" / "a.scene").string());  // beside the model first
  EXPECT_EQ(loadSceneFile(a).width, 10);
  std::string b = findSceneFor((root / "models" / "b.hf").string());
  EXPECT_EQ(b, (root / "scenes" / "b.scene").string());  // then ../scenes
  try {
    loadSceneFile(b);
    ADD_FAILURE() << "bad key accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), b + ":2: unknown key 'bogus'");
  }
  EXPECT_EQ(findSceneFor((root / "models" / "c.hf").string()), "");
  EXPECT_THROW(loadSceneFile((root / "none.scene").string()), SceneError);
  fs::remove_all(root);
}

}  // namespace
}  // namespace frep

namespace frep {
namespace {

// Every scene shipped in assets/scenes parses and belongs to a model in assets/models.
TEST(SceneFile, ShippedScenesParse) {
  namespace fs = std::filesystem;
  fs::path dir = fs::path(FREP_ASSETS_DIR) / "scenes";
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".scene") continue;
    ++n;
    Scene s = loadSceneFile(e.path().string());
    EXPECT_EQ(s.width, 256) << e.path();
    EXPECT_FALSE(s.camera.autoFrame) << e.path();
    fs::path model = fs::path(FREP_ASSETS_DIR) / "models" / e.path().stem();
    model += ".hf";
    EXPECT_TRUE(fs::exists(model)) << model;
    EXPECT_EQ(findSceneFor(model.string()), e.path().lexically_normal().string());
  }
  EXPECT_GE(n, 5);  // the five benchmark models at least
}

}  // namespace
}  // namespace frep
