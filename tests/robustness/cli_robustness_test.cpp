// The frep and hfc commands against hostile input, end to end: a full disk, scene numbers the
// renderers cannot handle, option values, oversized and endless inputs, budgets. Each failure
// must be a clear message and a non-zero exit, never a crash, a hang or a silent wrong file.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/robustness/shell.h"

namespace {

namespace fs = std::filesystem;

using frep::test::CmdResult;
using frep::test::q;
using frep::test::sh;

CmdResult frep(const std::string& args, const std::string& prefix = "") {
  return sh(prefix + FREP_BIN + " " + args);
}
CmdResult hfc(const std::string& args) { return sh(std::string(HFC_BIN) + " " + args); }

bool has(const CmdResult& r, const std::string& text) {
  return r.out.find(text) != std::string::npos;
}

fs::path tempDir(const std::string& name) {
  fs::path d = fs::path(testing::TempDir()) / ("frep_robust_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

size_t filesIn(const fs::path& d) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(d), fs::directory_iterator()));
}

const fs::path kSphere = fs::path(FREP_TEST_DATA) / "sphere.hf";
const std::string kCpu = " --backend cpu ";

// A full disk as the writer sees it: `ulimit -f` (KiB) with SIGXFSZ ignored, so that a write
// past the limit fails with EFBIG instead of killing the process.
TEST(CliRobustness, PngOnAFullDiskFailsAndKeepsTheOldFile) {
  fs::path d = tempDir("png_full");
  fs::path out = d / "out.png";
  CmdResult r = frep("render " + q(kSphere) + kCpu + "--size 32x32 -o " + q(out));
  ASSERT_EQ(r.rc, 0) << r.out;
  const std::string before = bytesOf(out);
  r = frep("render " + q(kSphere) + kCpu + "--size 512x512 -o " + q(out),
           "trap '' XFSZ; ulimit -f 2; ");
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_TRUE(has(r, "out.png: cannot write")) << r.out;
  EXPECT_FALSE(has(r, "wrote")) << r.out;
  EXPECT_EQ(bytesOf(out), before) << "the old PNG must survive";
  EXPECT_EQ(filesIn(d), 1u) << "no temporary may be left";
}

// Numbers past what the renderers trace (Embree asserts on ray origins past about 1.8e18; a
// float eye past 3.4e38 is infinite) are refused with the line that holds them, the same on
// both backends and in validate, before any backend starts.
TEST(CliRobustness, SceneNumbersTheRenderersCannotTraceAreRefused) {
  fs::path d = tempDir("numbers");
  const std::pair<std::string, std::string> cases[] = {
      {"camera.eye = 0 0 1e19\n", "scene.scene:1: camera.eye: coordinate 1e+19 is out of range"},
      {"camera.eye = 0 0 3.6e38\n",
       "scene.scene:1: camera.eye: coordinate 3.6e+38 is out of range"},
      {"camera.eye = 1e20 0 0\n", "scene.scene:1: camera.eye: coordinate 1e+20 is out of range"},
      {"size = 8x8\nbox.min = -1e18 -1 -1\nbox.max = 1 1e18 1\n",
       "scene.scene:2: box.min: coordinate -1e+18 is out of range"},
      {"light = 0 1e30 0\n", "scene.scene:1: light: coordinate 1e+30 is out of range"},
      {"box.min = -1e11 -1e11 -1e11\nbox.max = 1e11 1e11 1e11\ncamera.fov = 0.00001\n",
       "the camera (automatic, from the box and camera.fov) is out of the renderers' range"},
  };
  for (size_t i = 0; i < std::size(cases); ++i) {
    const auto& [text, message] = cases[i];
    write(d / "scene.scene", text);
    const std::string job = q(kSphere) + " --size 8x8 --scene " + q(d / "scene.scene");
    std::vector<std::string> cmds{"render --backend cpu " + job + " -o " + q(d / "x.png")};
    if (i == 0 || i == 3) {  // the same refusal on the GPU backend and in validate
      cmds.push_back("render --backend gpu " + job + " -o " + q(d / "x.png"));
      cmds.push_back("validate " + job);
    }
    for (const std::string& cmd : cmds) {
      CmdResult r = frep(cmd);
      EXPECT_EQ(r.rc, 1) << cmd << "\n" << text << r.out;
      EXPECT_TRUE(has(r, message)) << cmd << "\n" << text << r.out;
      EXPECT_FALSE(has(r, "parallel")) << r.out;
      EXPECT_FALSE(has(r, "Assertion")) << r.out;
    }
  }
  EXPECT_FALSE(fs::exists(d / "x.png"));
}

TEST(CliRobustness, HfcOptionValuesAreUsageErrors) {
  for (const char* v : {"abc", "''", "0", "-1", "1e3", "4294967297"}) {
    CmdResult r = hfc(q(kSphere) + " --loop-cap " + v);
    EXPECT_EQ(r.rc, 64) << v << r.out;
    EXPECT_TRUE(has(r, "--loop-cap: expects an integer >= 1")) << v << r.out;
  }
  for (const char* v : {"nan", "1,inf", "1,,2", "-nan"}) {
    CmdResult r = hfc(q(kSphere) + " --eval 0,0,0 --param " + v);
    EXPECT_EQ(r.rc, 64) << v << r.out;
    EXPECT_TRUE(has(r, "--param: expects finite numbers")) << v << r.out;
  }
  CmdResult r = hfc(q(kSphere) + " --eval nan,0,0");
  EXPECT_EQ(r.rc, 64) << r.out;
}

TEST(CliRobustness, DirectoriesAreNamedAsDirectories) {
  fs::path d = tempDir("dirs");
  CmdResult r = hfc(q(d));
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_TRUE(has(r, "is a directory, not a model file")) << r.out;
  EXPECT_FALSE(has(r, "no object")) << r.out;
  r = frep("render " + q(kSphere) + kCpu + "--size 8x8 --scene " + q(d) + " -o " + q(d / "x.png"));
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_TRUE(has(r, "is a directory, not a scene file")) << r.out;
  EXPECT_FALSE(fs::exists(d / "x.png"));
}

TEST(CliRobustness, FrepOptionValuesAreUsageErrors) {
  fs::path d = tempDir("frep_options");
  fs::current_path(d);
  CmdResult r = frep("render " + q(kSphere) + kCpu + "--size 8x8 -o ''");
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_FALSE(fs::exists(d / "sphere.png")) << "-o '' must not write MODEL.png";
  for (const char* v : {"1,,2", ",1", "1,", "1, ,2"}) {
    r = frep("render " + q(kSphere) + kCpu + "--size 8x8 --param '" + v + "' -o " + q(d / "p.png"));
    EXPECT_EQ(r.rc, 2) << v << r.out;
    EXPECT_TRUE(has(r, "--param: empty item")) << v << r.out;
  }
  write(d / "param.scene", "param = 1,,2\n");
  r = frep("render " + q(kSphere) + kCpu + "--scene " + q(d / "param.scene") + " -o " +
           q(d / "p.png"));
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_TRUE(has(r, "param.scene:1: param: empty item")) << r.out;
  EXPECT_FALSE(fs::exists(d / "p.png"));
}

TEST(CliRobustness, DiffIsCheckedBeforeComparingAndNeverOverwritesAnInput) {
  fs::path d = tempDir("diff");
  fs::path a = d / "a.exr", b = d / "b.exr";
  ASSERT_EQ(frep("render " + q(kSphere) + kCpu + "--size 16x16 -o " + q(a)).rc, 0);
  fs::copy_file(a, b);
  const std::string before = bytesOf(a);
  for (const fs::path& diff : {a, d / "." / "b.exr"}) {
    CmdResult r = frep("compare " + q(a) + " " + q(b) + " --diff " + q(diff));
    EXPECT_EQ(r.rc, 2) << r.out;
    EXPECT_TRUE(has(r, "is one of the inputs")) << r.out;
    EXPECT_FALSE(has(r, "PASS")) << "refused before comparing: " << r.out;
  }
  EXPECT_EQ(bytesOf(a), before);
  EXPECT_EQ(bytesOf(b), before);
  CmdResult r = frep("compare " + q(a) + " " + q(b) + " --diff " + q(d / "d.tif"));
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_TRUE(has(r, "--diff: the diff image must end in .png or .exr")) << r.out;
  EXPECT_FALSE(has(r, "PASS")) << "refused before comparing: " << r.out;
  r = frep("validate " + q(kSphere) + " --size 8x8 --diff " + q(d / "d.tif"));
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_FALSE(has(r, "gpu:")) << "refused before rendering: " << r.out;
}

// Environment-map errors name the scene line that set the map, and a corrupt PNG's libpng
// reason is part of frep's message, with no raw libpng line on the side.
TEST(CliRobustness, EnvironmentErrorsNameTheSceneLine) {
  fs::path d = tempDir("env");
  write(d / "missing.scene",
        "size = 8x8\nenvironment = nowhere\nreflection_depth = 1\nmaterial.reflectivity = "
        "0.5\n");
  for (const char* backend : {"cpu", "gpu", "auto"}) {
    CmdResult r = frep("render " + q(kSphere) + " --backend " + backend + " --scene " +
                       q(d / "missing.scene") + " -o " + q(d / "x.png"));
    EXPECT_EQ(r.rc, 1) << backend << r.out;
    EXPECT_TRUE(has(r, "missing.scene:2: environment: ")) << backend << r.out;
    EXPECT_FALSE(has(r, "falling back")) << backend << r.out;
  }
  fs::create_directories(d / "faces");
  ASSERT_EQ(frep("render " + q(kSphere) + kCpu + "--size 16x16 -o " + q(d / "faces" / "px.png")).rc,
            0);
  std::string png = bytesOf(d / "faces" / "px.png");
  for (const char* f : {"nx", "py", "ny", "pz", "nz"})
    fs::copy_file(d / "faces" / "px.png", d / "faces" / (std::string(f) + ".png"));
  png[png.size() / 2] ^= 0x5a;  // inside the compressed data
  std::ofstream(d / "faces" / "px.png", std::ios::binary) << png;
  write(d / "corrupt.scene",
        "size = 8x8\nreflection_depth = 1\nmaterial.reflectivity = 0.5\nenvironment = faces\n");
  CmdResult r = frep("render " + q(kSphere) + kCpu + "--scene " + q(d / "corrupt.scene") + " -o " +
                     q(d / "x.png"));
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_TRUE(has(r, "corrupt.scene:4: environment: ")) << r.out;
  EXPECT_TRUE(has(r, "px.png: cannot read environment face: ")) << r.out;
  EXPECT_FALSE(has(r, "libpng")) << r.out;
  EXPECT_FALSE(fs::exists(d / "x.png"));
}

// Inputs are read in blocks up to a limit: an endless file fails at once, clearly.
TEST(CliRobustness, EndlessInputsFailFast) {
  fs::path d = tempDir("endless");
  CmdResult r = hfc("/dev/zero");
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_TRUE(has(r, "'/dev/zero' is larger than the limit of 16 MiB for a model file")) << r.out;
  r = frep("render /dev/zero" + kCpu + "-o " + q(d / "x.png"));
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_TRUE(has(r, "larger than the limit of 16 MiB for a model file")) << r.out;
  r = frep("render " + q(kSphere) + kCpu + "--scene /dev/zero -o " + q(d / "x.png"));
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_TRUE(has(r, "/dev/zero: is larger than the limit of 16 MiB for a scene file")) << r.out;
}

// The frame's memory is estimated before anything is allocated and compared with what the
// process may have (here an address-space limit of 4 GB): the refusal carries both numbers,
// on both backends, and a render that fits still works under the same limit.
TEST(CliRobustness, RenderPastTheMemoryIsRefusedWithTheEstimate) {
  fs::path d = tempDir("memory");
  for (const char* backend : {" --backend cpu ", " --backend gpu "}) {
    CmdResult r =
        frep("render " + q(kSphere) + backend + "--size 16384x16384 -o " + q(d / "big.png"),
             "ulimit -v 4000000; ");
    EXPECT_EQ(r.rc, 1) << backend << r.out;
    EXPECT_TRUE(has(r, "a 16384x16384 render needs about 14.0 GiB of memory")) << r.out;
    EXPECT_TRUE(has(r, "are available")) << r.out;
  }
  CmdResult r = frep("render " + q(kSphere) + kCpu + "--size 32x32 -o " + q(d / "small.png"),
                     "ulimit -v 4000000; ");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_FALSE(fs::exists(d / "big.png"));
}

// The GPU compile budget: GLSL over the size budget is refused before compiling, and a
// first frame past the time budget is abandoned; --backend gpu then fails clearly.
TEST(CliRobustness, GpuCompileBudgetsFailClearly) {
  fs::path d = tempDir("gpu_budget");
  CmdResult r = frep("render " + q(kSphere) + " --backend gpu --size 8x8 -o " + q(d / "x.png"));
  if (r.rc != 0 && has(r, "GL")) GTEST_SKIP() << "no GL context: " << r.out;
  ASSERT_EQ(r.rc, 0) << r.out;
  r = frep("render " + q(kSphere) + " --backend gpu --gpu-budget 0.001 --size 8x8 -o " +
           q(d / "y.png"));
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_TRUE(has(r, "gpu backend: the GPU shader compile took longer than the budget of 0.001 s"))
      << r.out;
  EXPECT_FALSE(fs::exists(d / "y.png"));
  write(d / "turbulence.hf",
        "my_model(x[3], a[1])\n{\n  array xt[3];\n  xt[1] = x[1]; xt[2] = x[2]; xt[3] = "
        "x[3];\n  my_model = hfA_Turbulence(xt, 1e10);\n}\n");
  r = frep("render " + q(d / "turbulence.hf") + " --backend gpu --size 8x8 -o " + q(d / "t.png"));
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_TRUE(has(r, "KiB, over the GPU budget of 512 KiB")) << r.out;
}

}  // namespace
