// `frep view` end to end (run by CTest under xvfb-run, small images): a scripted view's
// screenshot against `frep render` of the view it saved, on each backend; live reload of a
// replaced, broken and fixed model; the adaptive scale during a drag and after it; time; the
// compare view; and the exits for a bad script and for no display.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>

#include "image/image_io.h"

namespace {

namespace fs = std::filesystem;

struct Result {
  int rc = -1;
  std::string out;
};

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

Result run(const std::string& cmd) {
  Result r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  int st = pclose(p);
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

fs::path tempDir(const std::string& name) {
  fs::path d =
      fs::temp_directory_path() / ("frep_view_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) {
  // Whole or not at all, so the viewer's watcher never reads half a file.
  fs::path tmp = p.string() + ".tmp";
  std::ofstream(tmp) << text;
  fs::rename(tmp, p);
}

bool haveDisplay() { return std::getenv("DISPLAY") != nullptr; }

std::string frep() { return FREP_BIN; }

// frep compare's verdict on two EXR files (0 = within the thresholds frep validate uses).
Result compare(const fs::path& a, const fs::path& b) {
  return run(frep() + " compare " + q(a) + " " + q(b));
}

const char* kWavy =
    "my_model(x[3], a[1])\n{\n  my_model = a[1]*a[1] - x[1]*x[1] - x[2]*x[2]/0.6 - x[3]*x[3]"
    " + 0.4*sin(3*x[1]);\n}\n";

class ScriptedView : public testing::TestWithParam<std::string> {};

// The script orbits, changes the method and the parameter, takes a screenshot and saves the
// view; frep render of the saved scene on the same backend gives the same picture.
TEST_P(ScriptedView, MatchesRenderOfSavedScene) {
  ASSERT_TRUE(haveDisplay()) << "no display: these tests run under xvfb-run (ctest does so)";
  const std::string backend = GetParam();
  fs::path d = tempDir("scripted_" + backend);
  write(d / "wavy.hf", kWavy);
  write(d / "s.txt", "orbit 35 20\nset method interval\nset param 3.5\nzoom 1.2\nscreenshot " +
                         (d / "shot").string() + "\nsave-scene " + (d / "saved.scene").string() +
                         "\nquit\n");
  Result v = run(frep() + " view " + q(d / "wavy.hf") + " --size 96x96 --backend " + backend +
                 " --no-panel --script " + q(d / "s.txt"));
  ASSERT_EQ(v.rc, 0) << v.out;
  ASSERT_TRUE(fs::exists(d / "shot.exr")) << v.out;
  ASSERT_TRUE(fs::exists(d / "shot.png")) << v.out;
  frep::Frame shot = frep::readExr((d / "shot.exr").string());
  EXPECT_EQ(shot.width, 96);
  double hits = 0;
  for (float h : shot.hit) hits += h;
  EXPECT_GT(hits, 0.05 * shot.pixels());
  Result r = run(frep() + " render " + q(d / "wavy.hf") + " --scene " + q(d / "saved.scene") +
                 " --backend " + backend + " -o " + q(d / "ref.exr"));
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("method: interval"), std::string::npos) << r.out;
  Result c = compare(d / "shot.exr", d / "ref.exr");
  EXPECT_EQ(c.rc, 0) << c.out;
}

INSTANTIATE_TEST_SUITE_P(, ScriptedView, testing::Values("cpu", "gpu"),
                         [](const auto& i) { return i.param; });

const char* kScene =
    "size = 64x64\nbox.min = -6 -6 -6\nbox.max = 6 6 6\ncamera.eye = 4 6 14\n"
    "camera.target = 0 0 0\n";

// Waits (up to 60 s) for a file the viewer writes.
bool waitFor(const fs::path& p) {
  for (int i = 0; i < 1200 && !fs::exists(p); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  return fs::exists(p);
}

// The model is replaced while the script waits for a reload: the next screenshot is the new
// model's. A syntax error keeps the viewer running with the last good image and the
// diagnostic in its log; the fix recovers.
TEST(LiveReload, ReplaceBreakAndFix) {
  ASSERT_TRUE(haveDisplay()) << "no display: these tests run under xvfb-run (ctest does so)";
  fs::path d = tempDir("reload");
  const std::string ball =
      "my_model(x[3], a[1])\n{\n  my_model = 16 - x[1]^2 - x[2]^2 - x[3]^2;\n}\n";
  const std::string box =
      "my_model(x[3], a[1])\n{\n  my_model = (3 - abs(x[1])) & (2 - abs(x[2])) & (4 - "
      "abs(x[3]));\n}\n";
  const std::string broken = "my_model(x[3], a[1])\n{\n  my_model = 16 - ;\n}\n";
  const std::string torus =
      "my_model(x[3], a[1])\n{\n  r = sqrt(x[1]^2 + x[3]^2) - 4;\n  my_model = 1.5^2 - r^2 - "
      "x[2]^2;\n}\n";
  write(d / "m.hf", ball);
  write(d / "m.scene", kScene);
  std::string script;
  for (int i = 0; i < 4; ++i)
    script += (i ? "wait-reload 30\n" : "wait 2\n") + std::string("screenshot ") +
              (d / ("s" + std::to_string(i))).string() + "\n";
  write(d / "s.txt", script + "quit\n");
  const std::string cmd = frep() + " view " + q(d / "m.hf") +
                          " --backend cpu --no-panel --script " + q(d / "s.txt") + " > " +
                          q(d / "log.txt") + " 2>&1";
  std::thread viewer([&] { std::system(cmd.c_str()); });
  bool ok = waitFor(d / "s0.exr");
  if (ok) write(d / "m.hf", box);
  ok = ok && waitFor(d / "s1.exr");
  if (ok) write(d / "m.hf", broken);
  ok = ok && waitFor(d / "s2.exr");
  if (ok) write(d / "m.hf", torus);
  ok = ok && waitFor(d / "s3.exr");
  viewer.join();
  std::stringstream log;
  log << std::ifstream(d / "log.txt").rdbuf();
  ASSERT_TRUE(ok) << log.str();

  const std::pair<std::string, std::string> renders[] = {{"box", box}, {"torus", torus}};
  for (const auto& [name, text] : renders) {
    write(d / (name + ".hf"), text);
    Result r = run(frep() + " render " + q(d / (name + ".hf")) + " --scene " + q(d / "m.scene") +
                   " --backend cpu -o " + q(d / (name + ".exr")));
    ASSERT_EQ(r.rc, 0) << r.out;
  }
  EXPECT_EQ(compare(d / "s1.exr", d / "box.exr").rc, 0) << log.str();
  EXPECT_NE(compare(d / "s0.exr", d / "box.exr").rc, 0);  // the reload did change the picture
  EXPECT_EQ(compare(d / "s2.exr", d / "s1.exr").rc, 0);   // the last good image stays
  EXPECT_NE(log.str().find("m.hf:3:"), std::string::npos) << log.str();
  EXPECT_NE(log.str().find("reload failed"), std::string::npos) << log.str();
  EXPECT_EQ(compare(d / "s3.exr", d / "torus.exr").rc, 0) << log.str();
}

// The HUD lines in the log: below full scale during a drag, full after it.
TEST(AdaptiveScale, DragThenIdle) {
  ASSERT_TRUE(haveDisplay()) << "no display: these tests run under xvfb-run (ctest does so)";
  fs::path d = tempDir("adaptive");
  write(d / "m.hf", "my_model(x[3], a[1])\n{\n  my_model = 16 - x[1]^2 - x[2]^2 - x[3]^2;\n}\n");
  write(d / "m.scene", std::string(kScene) + "size = 128x128\n");
  std::string script = "wait 3\n";
  for (int i = 0; i < 12; ++i) script += "orbit 3 1\nwait 1\n";
  script += "wait 60\nquit\n";
  write(d / "s.txt", script);
  // A target no frame can meet: every frame during the drag is at a reduced scale.
  Result v = run(frep() + " view " + q(d / "m.hf") +
                 " --backend cpu --no-panel --target-ms 0.01 --script " + q(d / "s.txt"));
  ASSERT_EQ(v.rc, 0) << v.out;
  std::regex line(R"(view: frame \d+ scale=([0-9.]+) size=(\d+)x(\d+))");
  std::vector<double> scales;
  for (std::sregex_iterator it(v.out.begin(), v.out.end(), line), end; it != end; ++it)
    scales.push_back(std::stod((*it)[1]));
  ASSERT_GE(scales.size(), 3u) << v.out;
  EXPECT_EQ(scales.front(), 1.0) << v.out;
  EXPECT_LT(*std::min_element(scales.begin(), scales.end()), 1.0) << v.out;
  EXPECT_EQ(scales.back(), 1.0) << v.out;
}

// Two times of the metamorphosis model: the pictures differ, and each is frep render's with
// the matching --param.
TEST(Time, TwoTimesMatchRenderParams) {
  ASSERT_TRUE(haveDisplay()) << "no display: these tests run under xvfb-run (ctest does so)";
  fs::path d = tempDir("time");
  const fs::path model = fs::path(FREP_ASSETS_DIR) / "models" / "metamorphosis.hf";
  const fs::path scene = fs::path(FREP_ASSETS_DIR) / "scenes" / "metamorphosis.scene";
  write(d / "s.txt", "time 0.15\nscreenshot " + (d / "t1").string() + "\ntime 0.85\nscreenshot " +
                         (d / "t2").string() + "\nquit\n");
  Result v = run(frep() + " view " + q(model) + " --scene " + q(scene) +
                 " --size 64x64 --backend cpu --no-panel --script " + q(d / "s.txt"));
  ASSERT_EQ(v.rc, 0) << v.out;
  for (const char* t : {"0.15", "0.85"}) {
    Result r = run(frep() + " render " + q(model) + " --scene " + q(scene) +
                   " --size 64x64 --backend cpu --param " + t + " -o " +
                   q(d / (std::string("r") + t + ".exr")));
    ASSERT_EQ(r.rc, 0) << r.out;
  }
  EXPECT_EQ(compare(d / "t1.exr", d / "r0.15.exr").rc, 0);
  EXPECT_EQ(compare(d / "t2.exr", d / "r0.85.exr").rc, 0);
  EXPECT_NE(compare(d / "t1.exr", d / "t2.exr").rc, 0);
}

// Colour of a w x h block of `f` at column x0, against all of `g` (largest |difference|).
float blockDifference(const frep::Frame& f, int x0, const frep::Frame& g) {
  if (f.height != g.height || x0 + g.width > f.width) return 1e30f;
  float d = 0;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x)
      for (int k = 0; k < 3; ++k)
        d = std::max(d, std::fabs(f.color[4 * (static_cast<size_t>(y) * f.width + x0 + x) + k] -
                                  g.color[4 * (static_cast<size_t>(y) * g.width + x) + k]));
  return d;
}

// The compare view through a script: side by side is the CPU frame on the left and the GPU
// frame on the right (each frep render's of the saved view), the diff view is frep compare
// --diff's colour map of the two, and the log has frep compare's verdict.
TEST(CompareView, SideBySideAndDiffMatchFrepCompare) {
  ASSERT_TRUE(haveDisplay()) << "no display: these tests run under xvfb-run (ctest does so)";
  fs::path d = tempDir("compare");
  write(d / "wavy.hf", kWavy);
  write(d / "s.txt",
        "orbit 30 15\nset param 3.5\ncompare side\nscreenshot " + (d / "side").string() +
            "\ncompare diff\nscreenshot " + (d / "diff").string() + "\ncompare off\nscreenshot " +
            (d / "off").string() + "\nsave-scene " + (d / "saved.scene").string() + "\nquit\n");
  Result v = run(frep() + " view " + q(d / "wavy.hf") + " --size 64x48 --backend cpu --no-panel" +
                 " --script " + q(d / "s.txt"));
  ASSERT_EQ(v.rc, 0) << v.out;
  EXPECT_NE(v.out.find("view: compare cpu against gpu: PASS"), std::string::npos) << v.out;
  for (const char* b : {"cpu", "gpu"}) {
    Result r = run(frep() + " render " + q(d / "wavy.hf") + " --scene " + q(d / "saved.scene") +
                   " --backend " + b + " -o " + q(d / (std::string(b) + ".exr")));
    ASSERT_EQ(r.rc, 0) << r.out;
  }
  Result c = run(frep() + " compare " + q(d / "cpu.exr") + " " + q(d / "gpu.exr") + " --diff " +
                 q(d / "ref_diff.exr"));
  ASSERT_EQ(c.rc, 0) << c.out;
  const frep::Frame cpu = frep::readExr((d / "cpu.exr").string());
  const frep::Frame gpu = frep::readExr((d / "gpu.exr").string());
  const frep::Frame side = frep::readExr((d / "side.exr").string());
  ASSERT_EQ(side.width, 128);
  ASSERT_EQ(side.height, 48);
  EXPECT_LT(blockDifference(side, 0, cpu), 1e-5f);
  EXPECT_LT(blockDifference(side, 64, gpu), 1e-5f);
  EXPECT_GT(blockDifference(side, 64, cpu), 0.0f);  // the halves are two renders
  const frep::Frame diff = frep::readExr((d / "diff.exr").string());
  const frep::Frame refDiff = frep::readExr((d / "ref_diff.exr").string());
  ASSERT_EQ(diff.width, 64);
  EXPECT_LT(blockDifference(diff, 0, refDiff), 1e-5f);
  EXPECT_GT(blockDifference(diff, 0, cpu), 0.05f);  // the map, not a render
  const frep::Frame off = frep::readExr((d / "off.exr").string());
  EXPECT_LT(blockDifference(off, 0, cpu), 1e-5f);
}

// A model colour with no value on half the sphere: the HUD line counts the NaN pixels as frep
// render's warning does.
TEST(Hud, CountsNanColourAsFrepRender) {
  ASSERT_TRUE(haveDisplay()) << "no display: these tests run under xvfb-run (ctest does so)";
  fs::path d = tempDir("hud_nan");
  write(d / "m.hf",
        "m(x[3], a[1], s[3])\n{\n  s[1] = sqrt(-x[1]);\n  s[2] = 0.5;\n  s[3] = 0.5;\n"
        "  m = 16 - x[1]^2 - x[2]^2 - x[3]^2;\n}\n");
  write(d / "s.txt", "wait 2\nquit\n");
  Result v = run(frep() + " view " + q(d / "m.hf") + " --size 48x48 --backend cpu --no-panel" +
                 " --script " + q(d / "s.txt"));
  ASSERT_EQ(v.rc, 0) << v.out;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(v.out, m, std::regex(R"(scale=1\.000 .* nan=(\d+))"))) << v.out;
  Result r = run(frep() + " render " + q(d / "m.hf") + " --size 48x48 --backend cpu");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_GT(std::stol(m[1]), 0);
  EXPECT_NE(r.out.find("frep: warning: " + std::string(m[1]) + " pixels had a NaN"),
            std::string::npos)
      << r.out << v.out;
}

// A bad script line is reported as file:line with exit 2, before any window; without a
// display the viewer says so and exits 1.
TEST(ViewExit, BadScriptAndNoDisplay) {
  fs::path d = tempDir("exit");
  write(d / "m.hf", "my_model(x[3], a[1])\n{\n  my_model = 16 - x[1]^2 - x[2]^2 - x[3]^2;\n}\n");
  write(d / "bad.txt", "orbit 10 10\n\nzoom\n");
  Result b = run(frep() + " view " + q(d / "m.hf") + " --backend cpu --script " + q(d / "bad.txt"));
  EXPECT_EQ(b.rc, 2) << b.out;
  EXPECT_NE(b.out.find((d / "bad.txt").string() + ":3: zoom: expected 1 argument"),
            std::string::npos)
      << b.out;
  Result n = run("env -u DISPLAY -u WAYLAND_DISPLAY " + frep() + " view " + q(d / "m.hf") +
                 " --backend cpu");
  EXPECT_EQ(n.rc, 1) << n.out;
  EXPECT_NE(n.out.find("cannot open a window"), std::string::npos) << n.out;
  EXPECT_NE(n.out.find("display"), std::string::npos) << n.out;
}

}  // namespace
