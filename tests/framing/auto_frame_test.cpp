// Auto-framing (render/auto_frame.h): the extent found by interval arithmetic holds the
// surface, the rays' box shrinks to it, and a bare model fills the image.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "cpu/cpu_renderer.h"
#include "hfc/compile.h"
#include "render/auto_frame.h"
#include "render/camera.h"

namespace frep {
namespace {

namespace fs = std::filesystem;

hfc::Program compileText(const std::string& text) {
  hfc::CompiledModel m = hfc::compileSource(text, "test.hf", {});
  EXPECT_TRUE(m.ok);
  return std::move(m.program);
}

// The hit pixels' bounding box, as shares of the image width and height.
void hitSpan(const Frame& f, double& wShare, double& hShare, long& hits) {
  int x0 = f.width, x1 = -1, y0 = f.height, y1 = -1;
  hits = 0;
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x)
      if (f.hit[static_cast<size_t>(y) * f.width + x] > 0.5f) {
        ++hits;
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
  wShare = x1 < 0 ? 0 : (x1 - x0 + 1.0) / f.width;
  hShare = y1 < 0 ? 0 : (y1 - y0 + 1.0) / f.height;
}

TEST(AutoFrame, SmallSphereExtentHoldsItAndShrinksTheBox) {
  hfc::Program p = compileText("m(x[3], a[1]) { m = 1 - (x[1]-2)^2 - x[2]^2 - x[3]^2; }");
  Scene s;
  Framing f = findFraming(p, s);
  ASSERT_TRUE(f.found);
  EXPECT_GT(f.passes, 1);
  const Vec3 c{2, 0, 0};
  for (int a = 0; a < 3; ++a) {
    EXPECT_LE(f.extentMin[a], c[a] - 1.0f);
    EXPECT_GE(f.extentMax[a], c[a] + 1.0f);
    EXPECT_GT(f.extentMin[a], c[a] - 1.5f);  // tight: within half a radius
    EXPECT_LT(f.extentMax[a], c[a] + 1.5f);
    EXPECT_LE(f.boxMin[a], f.extentMin[a]);
    EXPECT_GE(f.boxMax[a], f.extentMax[a]);
  }
  applyFraming(s, f);
  EXPECT_EQ(s.boxMin, f.boxMin);
  EXPECT_TRUE(s.camera.autoFrame);
  EXPECT_NE(describeFraming(f).find("framing: extent"), std::string::npos);
}

TEST(AutoFrame, NothingInTheBoxIsSaidAndKeepsTheBox) {
  hfc::Program p = compileText("m(x[3], a[1]) { m = 1 - (x[1]-50)^2 - x[2]^2 - x[3]^2; }");
  Scene s;
  Framing f = findFraming(p, s);
  EXPECT_FALSE(f.found);
  applyFraming(s, f);
  EXPECT_EQ(s.boxMin, Vec3(-10));
  EXPECT_EQ(s.boxMax, Vec3(10));
  EXPECT_NE(describeFraming(f).find("no surface found in the box"), std::string::npos);
}

TEST(AutoFrame, ParametersMoveTheExtent) {
  hfc::Program p = compileText("m(x[3], a[1]) { m = 1 - (x[1]-a[1])^2 - x[2]^2 - x[3]^2; }");
  std::vector<double> at3{3.0}, atm4{-4.0};
  Framing f3 = findFraming(p, at3, Vec3(-10), Vec3(10));
  Framing f4 = findFraming(p, atm4, Vec3(-10), Vec3(10));
  ASSERT_TRUE(f3.found && f4.found);
  EXPECT_GT(f3.extentMin[0], 1.0f);
  EXPECT_LT(f4.extentMax[0], -2.0f);
}

// Every conformance case that compiles and has a surface in its box fills at least 20% of
// the image's width or height when rendered bare (no scene: default box and auto camera).
TEST(AutoFrame, ConformanceModelsFillTheImage) {
  fs::path dir = fs::path(FREP_SHARED_DIR) / "conformance" / "cases";
  if (!fs::is_directory(dir)) GTEST_SKIP() << "no conformance cases at " << dir;
  std::vector<fs::path> models;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".hf") models.push_back(e.path());
  std::sort(models.begin(), models.end());
  int framed = 0, empty = 0;
  for (const fs::path& m : models) {
    hfc::CompiledModel cm = hfc::compileFile(m.string(), {});
    if (!cm.ok || cm.program.xDim != 3) continue;
    Scene s;
    s.width = s.height = 64;
    Framing f = findFraming(cm.program, s);
    if (!f.found) {
      ++empty;
      continue;
    }
    auto r = cpu::makeCpuRenderer(cm.program, {});
    RenderInfo info;
    Scene framedScene = s;
    applyFraming(framedScene, f);
    Frame frame = r->render(framedScene, info);
    double w, h;
    long hits;
    hitSpan(frame, w, h, hits);
    if (hits == 0) {
      // No surface where the extent is: there must be none in the whole box either (a point,
      // a constant, all inside), or the framing lost it.
      Frame whole = r->render(s, info);
      hitSpan(whole, w, h, hits);
      EXPECT_EQ(hits, 0) << m.filename() << ": the framed render misses what the box shows; "
                         << describeFraming(f);
      ++empty;
      continue;
    }
    ++framed;
    EXPECT_GE(std::max(w, h), 0.2) << m.filename() << ": fills " << 100 * w << "% x " << 100 * h
                                   << "%; " << describeFraming(f);
  }
  std::printf("%d models framed, %d with no visible surface in the box\n", framed, empty);
  EXPECT_GT(framed, 10);
}

}  // namespace
}  // namespace frep
