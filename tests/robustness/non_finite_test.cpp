// NaN and inf never reach a frame silently: an environment map whose faces are NaN and a model
// colour with no value are counted and reported by `frep render` (`frep: warning: N ...`), the
// written image holds no NaN, and the CPU and GPU backends give the same image and the same
// counts (docs/ray_methods.md "NaN: outside, and never in a pixel").
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <string>

#include "image/image_io.h"
#include "tests/robustness/shell.h"

namespace {

namespace fs = std::filesystem;

using frep::test::CmdResult;
using frep::test::q;
using frep::test::sh;

fs::path tempDir(const std::string& name) {
  fs::path d = fs::path(testing::TempDir()) / ("frep_nonfinite_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Six 8x8 faces of one colour value (NaN, or 0 for the reference map).
void writeEnvironment(const fs::path& dir, float value) {
  fs::create_directories(dir);
  frep::Frame face;
  face.resize(8, 8);
  for (size_t i = 0; i < face.pixels(); ++i)
    for (int k = 0; k < 3; ++k) face.color[4 * i + k] = value;
  for (const char* name : {"px", "nx", "py", "ny", "pz", "nz"})
    frep::writeExr(face, (dir / (std::string(name) + ".exr")).string());
}

// A mirror sphere reflecting the environment `env`.
void writeMirrorScene(const fs::path& scene, const fs::path& env) {
  std::ofstream(scene) << "size = 32x32\nbox.min = -5 -5 -5\nbox.max = 5 5 5\n"
                          "camera.eye = 0 2 12\ncamera.target = 0 0 0\ncamera.fov = 40\n"
                          "material.reflectivity = 1\nreflection_depth = 1\n"
                          "environment = "
                       << env.string() << "\n";
}

// A sphere whose red channel has no value on its +x half (sqrt of a negative).
void writeNanColourModel(const fs::path& model) {
  std::ofstream(model) << "nancol(x[3], a[1], s[3])\n{\n  array c[3];\n  c = [0, 0, 0];\n"
                          "  s[1] = sqrt(-x[1]);\n  s[2] = 0.5;\n  s[3] = 0.5;\n"
                          "  nancol = hfSphere(x, c, 4);\n}\n";
}

CmdResult render(const std::string& args, const std::string& backend, const fs::path& out) {
  return sh(std::string(FREP_BIN) + " render " + args + " --backend " + backend + " -o " + q(out));
}

// The number in the first "frep: warning: N <what>" line, or -1.
long warned(const std::string& log, const std::string& what) {
  std::smatch m;
  if (!std::regex_search(log, m, std::regex("frep: warning: ([0-9]+) " + what))) return -1;
  return std::stol(m[1]);
}

long nonFinite(const frep::Frame& f) {
  long n = 0;
  for (float c : f.color) n += !std::isfinite(c);
  return n;
}

float maxColourDifference(const frep::Frame& a, const frep::Frame& b) {
  if (a.color.size() != b.color.size()) return std::numeric_limits<float>::infinity();
  float d = 0;
  for (size_t i = 0; i < a.color.size(); ++i) d = std::max(d, std::fabs(a.color[i] - b.color[i]));
  return d;
}

// The GPU backend needs a GL context; the only reason to skip.
bool haveGl(const fs::path& dir, std::string& why) {
  CmdResult r = render(std::string("'") + FREP_TEST_DATA + "/sphere.hf' --size 8x8", "gpu",
                       dir / "gl_probe.exr");
  why = r.out;
  return r.rc == 0 || r.out.find("context") == std::string::npos;
}

TEST(NonFinite, NanEnvironmentFacesReadAsZeroOnBothBackends) {
  fs::path d = tempDir("env");
  writeEnvironment(d / "nan_env", std::numeric_limits<float>::quiet_NaN());
  writeEnvironment(d / "zero_env", 0.0f);
  writeMirrorScene(d / "nan.scene", d / "nan_env");
  writeMirrorScene(d / "zero.scene", d / "zero_env");
  const std::string sphere = std::string("'") + FREP_TEST_DATA + "/sphere.hf' --scene ";
  std::string why;
  if (!haveGl(d, why)) GTEST_SKIP() << "no GL context: " << why;
  frep::Frame images[2], zero[2];
  const char* backends[2] = {"cpu", "gpu"};
  for (int b = 0; b < 2; ++b) {
    SCOPED_TRACE(backends[b]);
    const fs::path out = d / (std::string(backends[b]) + ".exr");
    CmdResult r = render(sphere + q(d / "nan.scene"), backends[b], out);
    ASSERT_EQ(r.rc, 0) << r.out;
    // 6 faces of 8x8 texels, every one NaN; the warning names the map.
    EXPECT_EQ(warned(r.out, "texels of the environment"), 6 * 64) << r.out;
    EXPECT_NE(r.out.find((d / "nan_env").string()), std::string::npos) << r.out;
    images[b] = frep::readExr(out.string());
    EXPECT_EQ(nonFinite(images[b]), 0);
    // NaN texels read as 0: the image of an all-zero map, and no colour warning.
    const fs::path ref = d / (std::string(backends[b]) + "_zero.exr");
    r = render(sphere + q(d / "zero.scene"), backends[b], ref);
    ASSERT_EQ(r.rc, 0) << r.out;
    EXPECT_EQ(warned(r.out, "texels"), -1) << r.out;
    zero[b] = frep::readExr(ref.string());
    EXPECT_EQ(maxColourDifference(images[b], zero[b]), 0.0f);
  }
  EXPECT_LT(maxColourDifference(images[0], images[1]), 1e-3f);
  // The mirror shows the map: most of the sphere is black.
  long black = 0;
  for (size_t i = 0; i < images[0].pixels(); ++i)
    black += images[0].hit[i] > 0.5f && images[0].color[4 * i] == 0.0f;
  EXPECT_GT(black, 100);
}

TEST(NonFinite, NanModelColourIsCountedAndTheSameOnBothBackends) {
  fs::path d = tempDir("colour");
  writeNanColourModel(d / "nancol.hf");
  std::string why;
  if (!haveGl(d, why)) GTEST_SKIP() << "no GL context: " << why;
  frep::Frame images[2];
  long counts[2];
  const char* backends[2] = {"cpu", "gpu"};
  for (int b = 0; b < 2; ++b) {
    SCOPED_TRACE(backends[b]);
    const fs::path out = d / (std::string(backends[b]) + ".exr");
    CmdResult r = render(q(d / "nancol.hf") + " --size 32x32", backends[b], out);
    ASSERT_EQ(r.rc, 0) << r.out;
    counts[b] = warned(r.out, "pixels had a NaN or inf colour");
    images[b] = frep::readExr(out.string());
    EXPECT_EQ(nonFinite(images[b]), 0);
    // Each counted pixel is a hit on the +x half whose red channel had no value and is now 0
    // (elsewhere red is sqrt(-x) > 0 lit); the other channels keep their shading.
    long zeroRed = 0, hits = 0;
    for (size_t i = 0; i < images[b].pixels(); ++i) {
      if (images[b].hit[i] < 0.5f) continue;
      ++hits;
      zeroRed += images[b].color[4 * i] == 0.0f && images[b].color[4 * i + 1] > 0.0f;
    }
    EXPECT_EQ(counts[b], zeroRed) << r.out;
    EXPECT_GT(counts[b], hits / 4) << r.out;
  }
  EXPECT_EQ(counts[0], counts[1]);
  EXPECT_LT(maxColourDifference(images[0], images[1]), 1e-3f);
}

}  // namespace
