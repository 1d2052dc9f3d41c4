// End-to-end tests of build/bin/frep (and of hfc's command line): exit codes, messages, help,
// versions and output files.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "image/image_io.h"
#include "render/camera.h"

namespace frep {
namespace {

namespace fs = std::filesystem;

struct CmdResult {
  int rc = -1;
  std::string out;  // stdout and stderr together
};

// Runs `envPrefix BIN args` through the shell.
CmdResult run(const std::string& bin, const std::string& args, const std::string& envPrefix) {
  std::string cmd = envPrefix + bin + " " + args + " 2>&1";
  CmdResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

CmdResult frep(const std::string& args, const std::string& envPrefix = "") {
  return run(FREP_BIN, args, envPrefix);
}
CmdResult hfc(const std::string& args) { return run(HFC_BIN, args, ""); }

bool has(const CmdResult& r, const std::string& text) {
  return r.out.find(text) != std::string::npos;
}

fs::path tempDir(const std::string& name) {
  fs::path d = fs::path(testing::TempDir()) / ("frep_cli_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string q(const fs::path& p) {
  std::string s(1, '\'');  // appends: gcc 12 warns falsely on "'" + std::string
  return s.append(p.string()).append(1, '\'');
}
const fs::path kSphere = fs::path(FREP_TEST_DATA) / "sphere.hf";

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(frep("").rc, 2);
  CmdResult r = frep("paint x.hf");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("unknown command 'paint'"), std::string::npos) << r.out;
  r = frep("render " + q(kSphere) + " --size 12");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("--size: expected a size WxH"), std::string::npos) << r.out;
  r = frep("render " + q(kSphere) + " --backend quantum");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("--backend: expected gpu or cpu"), std::string::npos) << r.out;
  r = frep("render " + q(kSphere) + " --colour red");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("unknown option --colour"), std::string::npos) << r.out;
  EXPECT_EQ(frep("render " + q(kSphere) + " --backend gpu --reference").rc, 2);
  EXPECT_EQ(frep("compare only_one.exr").rc, 2);
}

// Each command's help lists its own options with their defaults, on stdout, exit 0.
TEST(Cli, HelpOfEveryCommand) {
  struct Case {
    std::string args;
    std::vector<std::string> mentions;
  };
  const Case cases[] = {
      {"--help", {"render", "compare", "validate", "--version"}},
      {"render --help",
       {"MODEL", "-o", "--size", "--method", "--frames", "--backend", "--context", "--reference",
        "default: auto"}},
      {"compare --help",
       {"A.exr", "--diff", "--max-mask", "--max-depth-rel", "default: 0.0001", "--color-frac",
        "default: 0.99"}},
      {"validate --help", {"MODEL", "--save", "--reference", "--context", "--max-normal-deg"}},
  };
  for (const Case& c : cases) {
    CmdResult r = frep(c.args + " 2>/dev/null");  // stdout only
    EXPECT_EQ(r.rc, 0) << c.args << "\n" << r.out;
    EXPECT_TRUE(has(r, "Usage:")) << c.args << "\n" << r.out;
    for (const std::string& m : c.mentions)
      EXPECT_TRUE(has(r, m)) << c.args << ": no " << m << "\n" << r.out;
  }
  CmdResult r = frep("render -h");
  EXPECT_EQ(r.rc, 0);
  EXPECT_TRUE(has(r, "--frames")) << r.out;
  r = hfc("--help 2>/dev/null");
  EXPECT_EQ(r.rc, 0) << r.out;
  for (const char* m :
       {"Usage:", "MODEL", "--dump", "--eval", "--loop-cap", "default: 100000", "conform"})
    EXPECT_TRUE(has(r, m)) << "no " << m << "\n" << r.out;
}

TEST(Cli, VersionNamesReleaseAndCommit) {
  std::regex version(R"(\d+\.\d+\.\d+, |\d+\.\d+\.\d+ \()");
  std::regex commit(R"(git ([0-9a-f]{4,}(-dirty)?|unknown)\))");
  CmdResult r = frep("--version");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(r.out.rfind("frep ", 0), 0u) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, version)) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, commit)) << r.out;
  r = hfc("--version");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(r.out.rfind("hfc ", 0), 0u) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, version)) << r.out;
  EXPECT_TRUE(std::regex_search(r.out, commit)) << r.out;
}

// A value of the wrong type is a usage error (frep 2, hfc 64) naming the option and the value.
TEST(Cli, BadValuesNameTheOption) {
  struct Case {
    std::string args, mention;
  };
  const Case cases[] = {
      {"render " + q(kSphere) + " --frames lots", "--frames: 'lots' is not an integer"},
      {"render " + q(kSphere) + " --frames 0", "--frames: 0 is out of range [1, 100000]"},
      {"render " + q(kSphere) + " --size 64by64", "--size: expected a size WxH"},
      {"render " + q(kSphere) + " --size 64xbig", "--size: 'big' is not an integer"},
      {"render " + q(kSphere) + " --method sideways", "--method: unknown method 'sideways'"},
      {"render " + q(kSphere) + " --param 1,two", "--param: 'two' is not a finite number"},
      {"render " + q(kSphere) + " --context vulkan",
       "--context: expected auto|egl|egl-device|osmesa"},
      {"render", "MODEL is required"},
      {"compare a.exr b.exr --max-color much", "--max-color: 'much' is not a number"},
      {"compare a.exr b.exr --depth-frac 2", "--depth-frac: expected a value in [0, 1], got 2"},
      {"validate " + q(kSphere) + " --max-normal-deg -1",
       "--max-normal-deg: expected a value >= 0"},
      {"validate " + q(kSphere) + " --backend gpu", "unknown option --backend"},
  };
  for (const Case& c : cases) {
    CmdResult r = frep(c.args);
    EXPECT_EQ(r.rc, 2) << c.args << "\n" << r.out;
    EXPECT_TRUE(has(r, c.mention)) << c.args << ": no '" << c.mention << "'\n" << r.out;
  }
  const Case hfcCases[] = {
      {q(kSphere) + " --loop-cap many", "--loop-cap: expects an integer >= 1, got 'many'"},
      {q(kSphere) + " --eval 1,x", "--eval: expects 1 to 4 numbers"},
      {q(kSphere) + " --dump bytes", "--dump: expects tokens, ast, ir or glsl"},
      {q(kSphere) + " --colour red", "unknown option --colour"},
      {"conform", "DIR is required"},
  };
  for (const Case& c : hfcCases) {
    CmdResult r = hfc(c.args);
    EXPECT_EQ(r.rc, 64) << c.args << "\n" << r.out;
    EXPECT_TRUE(has(r, c.mention)) << c.args << ": no '" << c.mention << "'\n" << r.out;
  }
  EXPECT_EQ(hfc("").rc, 64);
}

TEST(Cli, UnreadableModelFailsWithoutOutput) {
  fs::path d = tempDir("unreadable");
  CmdResult r = frep("render " + q(d / "missing.hf") + " -o " + q(d / "out.png"));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.out.find("cannot read model"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "out.png"));
  EXPECT_TRUE(fs::is_empty(d));
}

TEST(Cli, BadOutputNameIsRefusedBeforeRendering) {
  fs::path d = tempDir("badout");
  CmdResult r = frep("render " + q(kSphere) + " -o " + q(d / "out.bmp"));
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("must end in .png or .exr"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::is_empty(d));
}

TEST(Cli, BadSceneValueNamesFileAndLine) {
  fs::path d = tempDir("badscene");
  write(d / "bad.scene", "# a scene\nsize = 64x64\ncamera.fov = wide\n");
  CmdResult r =
      frep("render " + q(kSphere) + " --scene " + q(d / "bad.scene") + " -o " + q(d / "out.png"));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(
      r.out.find((d / "bad.scene").string() + ":3: camera.fov: 'wide' is not a finite number"),
      std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(d / "out.png"));
}

TEST(Cli, SceneBesideTheModelIsUsedAutomatically) {
  fs::path d = tempDir("autoscene");
  fs::copy_file(kSphere, d / "ball.hf");
  write(d / "ball.scene", "size = 32x32\nmethod = sideways\n");
  CmdResult r = frep("render " + q(d / "ball.hf") + " -o " + q(d / "out.exr"));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.out.find((d / "ball.scene").string() + ":2: method: unknown method 'sideways'"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(d / "out.exr"));
}

Frame sphereFrame(int w, int h) {
  Frame f;
  f.resize(w, h);
  for (size_t i = 0; i < f.pixels(); ++i)
    f.hit[i] = (i % 5) != 0, f.depth[i] = 3, f.normal[3 * i + 1] = 1;
  return f;
}

TEST(Cli, CompareExitCodesAndDiff) {
  fs::path d = tempDir("compare");
  Frame a = sphereFrame(40, 40), b = a;
  writeExr(a, (d / "a.exr").string());
  CmdResult same = frep("compare " + q(d / "a.exr") + " " + q(d / "a.exr"));
  EXPECT_EQ(same.rc, 0) << same.out;
  EXPECT_NE(same.out.find("PASS"), std::string::npos);
  for (size_t i = 0; i < b.pixels(); i += 2) b.depth[i] = 3.01f;  // half the pixels off by 0.3%
  writeExr(b, (d / "b.exr").string());
  CmdResult diff =
      frep("compare " + q(d / "a.exr") + " " + q(d / "b.exr") + " --diff " + q(d / "d.png"));
  EXPECT_EQ(diff.rc, 1) << diff.out;
  EXPECT_NE(diff.out.find("FAIL"), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "d.png"));
  CmdResult loose =
      frep("compare " + q(d / "a.exr") + " " + q(d / "b.exr") + " --max-depth-rel 0.01");
  EXPECT_EQ(loose.rc, 0) << loose.out;
  CmdResult missing = frep("compare " + q(d / "a.exr") + " " + q(d / "none.exr"));
  EXPECT_EQ(missing.rc, 2) << missing.out;
  EXPECT_EQ(frep("compare " + q(d / "a.exr") + " " + q(d / "a.exr") + " --depth-frac 2").rc, 2);
}

TEST(Cli, ModelErrorsAreReportedWithPosition) {
  fs::path d = tempDir("broken");
  write(d / "broken.hf", "my_model(x[3], a[1])\n{\n  my_model = 25 - ;\n}\n");
  CmdResult r = frep("render " + q(d / "broken.hf") + " -o " + q(d / "out.png"));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.out.find("broken.hf:3:"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "out.png"));
}

TEST(Cli, AnalyticRefusalNamesTheCulpritOnceWithoutFallback) {
  fs::path d = tempDir("analytic");
  write(d / "wavy.hf",
        "my_model(x[3], a[1])\n{\n  my_model = 9 - x[1]^2 - x[2]^2 - x[3]^2 + sin(x[1]);\n}\n");
  CmdResult r = frep("render " + q(d / "wavy.hf") + " --method analytic -o " + q(d / "out.png"));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.out.find("non-polynomial operation 'sin' at 3:"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("falling back"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "out.png"));
}

// The sphere of radius 5 under the default auto-framed camera, which frames the box frep
// render printed ("framing: ..., box (x y z)..(x y z)"): hit share, the centre pixel's depth
// (distance to the box centre minus the radius) and its outward normal.
void checkSphere(const fs::path& exr, int w, const std::string& out) {
  Frame f = readExr(exr.string());
  ASSERT_EQ(f.width, w);
  double hits = 0;
  for (float h : f.hit) hits += h;
  Scene s;
  s.width = s.height = w;
  std::smatch box;
  const std::string num = "([-0-9.e+]+)";
  ASSERT_TRUE(std::regex_search(out, box,
                                std::regex("box \\(" + num + " " + num + " " + num +
                                           "\\)\\.\\.\\(" + num + " " + num + " " + num + "\\)")))
      << out;
  for (int k = 0; k < 3; ++k)
    s.boxMin[k] = std::stof(box[1 + k].str()), s.boxMax[k] = std::stof(box[4 + k].str());
  CameraFrame cam = cameraFrame(s);
  double dist = std::sqrt(dot(cam.eye, cam.eye));
  double expectShare = M_PI * std::pow(std::tan(std::asin(5 / dist)) / cam.tanHalfFov, 2) / 4;
  EXPECT_NEAR(hits / f.pixels(), expectShare, 0.02);
  size_t c = static_cast<size_t>(w / 2) * w + w / 2;
  ASSERT_EQ(f.hit[c], 1.0f);
  Vec3 d = primaryDirection(cam, w / 2, w / 2, w, w);
  // Ray-sphere intersection from the eye along d.
  double b = dot(cam.eye, d), cc = dot(cam.eye, cam.eye) - 25;
  double t = -b - std::sqrt(b * b - cc);
  EXPECT_NEAR(f.depth[c], t, 1e-3 * t);
  Vec3 p = cam.eye + d * static_cast<float>(t);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(f.normal[3 * c + k], p[k] / 5, 1e-2);
  EXPECT_EQ(f.hit[0], 0.0f);
  for (size_t i = 0; i < f.pixels(); ++i) {
    if (f.hit[i] > 0) {
      ASSERT_TRUE(std::isfinite(f.depth[i])) << i;
    }
  }
}

const char* kBackend = "gpu";

TEST(Cli, RendersTheSphereToExrAndPng) {
  fs::path d = tempDir("sphere");
  CmdResult r = frep("render " + q(kSphere) + " --size 64x64 --backend " + kBackend + " -o " +
                     q(d / "s.exr"));
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("method: approx"), std::string::npos) << r.out;
  checkSphere(d / "s.exr", 64, r.out);
  r = frep("render " + q(kSphere) + " --size 48x32 --backend " + kBackend + " -o " +
           q(d / "s.png"));
  ASSERT_EQ(r.rc, 0) << r.out;
  Image png = readImage((d / "s.png").string());
  EXPECT_EQ(png.width, 48);
  EXPECT_EQ(png.height, 32);
  EXPECT_EQ(std::distance(fs::directory_iterator(d), fs::directory_iterator()), 2);
}

TEST(Cli, FramesEndsWithOneTimingLine) {
  CmdResult r = frep("render " + q(kSphere) + " --size 32x32 --frames 3 --backend " + kBackend);
  ASSERT_EQ(r.rc, 0) << r.out;
  std::string last = r.out.substr(0, r.out.find_last_not_of('\n') + 1);
  last = last.substr(last.rfind('\n') + 1);
  EXPECT_TRUE(
      std::regex_match(last, std::regex(R"(frames=3 median_ms=[0-9.]+ fps=[0-9.]+ device=.+)")))
      << last;
  EXPECT_EQ(r.out.find("frames="), r.out.rfind("frames="));  // exactly one such line
}

// The CPU's --stats with --frames: the instructions of the stats line, and before the timing
// line the bound they give at /proc/cpuinfo's clock on the renderer's threads, whose figures
// follow from the line's own numbers.
TEST(Cli, StatsWithFramesGiveTheLaneOpBound) {
  CmdResult r = frep("render " + q(kSphere) + " --size 32x32 --frames 2 --stats --backend cpu");
  ASSERT_EQ(r.rc, 0) << r.out;
  std::smatch s, b;
  ASSERT_TRUE(std::regex_search(r.out, s, std::regex(R"(stats: .* instructions=([0-9]+) )")))
      << r.out;
  ASSERT_TRUE(std::regex_search(
      r.out, b,
      std::regex(
          R"(bound: instructions=([0-9]+) cores=([0-9]+) lanes=16 clock=([0-9]+) MHz: )"
          R"(([0-9.e+-]+) ms; the median frame \(([0-9.e+-]+) ms\) is ([0-9.e+-]+) times it)")))
      << r.out;
  EXPECT_EQ(s[1], b[1]);
  EXPECT_GT(std::stol(s[1]), 0);
  const double instructions = std::stod(b[1]), cores = std::stod(b[2]), mhz = std::stod(b[3]);
  const double boundMs = std::stod(b[4]), frameMs = std::stod(b[5]), times = std::stod(b[6]);
  const double want = instructions / (cores * 16 * mhz * 1e3);
  EXPECT_NEAR(boundMs, want, 0.01 * want);  // three digits printed
  EXPECT_NEAR(times, frameMs / boundMs, 0.02 * times);
  EXPECT_LT(r.out.find("bound: "), r.out.find("frames=2 "));  // the timing line stays last
}

TEST(Cli, DefaultBackendRenders) {
  fs::path d = tempDir("default");
  CmdResult r = frep("render " + q(kSphere) + " --size 32x32 -o " + q(d / "s.exr"));
  ASSERT_EQ(r.rc, 0) << r.out;
  checkSphere(d / "s.exr", 32, r.out);
}

TEST(Cli, CpuBackendRendersTheSphere) {
  fs::path d = tempDir("cpu");
  CmdResult r = frep("render " + q(kSphere) + " --size 64x64 --backend cpu -o " + q(d / "s.exr"));
  ASSERT_EQ(r.rc, 0) << r.out;
  checkSphere(d / "s.exr", 64, r.out);
}

// No EGL vendor library (glvnd finds none): the default backend warns and falls back to the
// CPU; an explicit --backend gpu fails and writes nothing.
TEST(Cli, GpuFailureFallsBackUnlessGpuWasExplicit) {
  fs::path d = tempDir("fallback");
  std::string env = "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/vendor.json ";
  std::string args = "render " + q(kSphere) + " --context egl --size 16x16 -o ";
  CmdResult r = frep(args + q(d / "auto.exr"), env);
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("GPU backend failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("falling back to the CPU backend"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("backend: cpu"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(d / "auto.exr"));
  r = frep(args + q(d / "gpu.exr") + " --backend gpu", env);
  EXPECT_EQ(r.rc, 1) << r.out;
  EXPECT_NE(r.out.find("frep: error: gpu backend:"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "gpu.exr"));
}

TEST(Cli, ValidateSphereGpuAgainstCpu) {
  CmdResult r = frep("validate " + q(kSphere) + " --size 64x64");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("PASS"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace frep
