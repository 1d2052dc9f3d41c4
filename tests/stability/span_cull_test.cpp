// Span culling (docs/ray_methods.md, "Span culling"): only the stability suite's huge box
// turns it on, and no model with a loop; the sample runs it takes out of a search are all on the
// searched side and never the first bracket's two samples; the CPU kernel gives the same hits with
// it and far fewer evaluated points; the GPU gives the same image with it as without.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "cpu/approx_kernel.h"
#include "gpu/gpu_renderer.h"
#include "hfc/batch/batch_evaluator.h"
#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"
#include "hfc/methods/sign_grid.h"
#include "hfc/methods/span_cull.h"
#include "render/camera.h"
#include "render/scene_file.h"
#include "tests/renderer/backend.h"
#include "tests/stability/hit_pixels.h"

namespace frep {
namespace {

namespace fs = std::filesystem;

struct Model {
  hfc::Program program;
  Scene scene;
  std::string path;
};

Model load(const std::string& dir, const std::string& name) {
  Model m;
  m.path = std::string(FREP_ASSETS_DIR) + dir + name + ".hf";
  hfc::CompiledModel cm = hfc::compileFile(m.path);
  EXPECT_TRUE(cm.ok) << m.path;
  m.program = cm.program;
  m.scene = loadSceneFile(findSceneFor(m.path));
  return m;
}

bool pays(const hfc::Program& p, const Scene& s) {
  const float lo[3] = {s.boxMin.x, s.boxMin.y, s.boxMin.z};
  const float hi[3] = {s.boxMax.x, s.boxMax.y, s.boxMax.z};
  return hfc::spanCullPays(p, lo, hi, s.method.step, s.method.maxSteps);
}

// A loop that ends at every point of the huge box but not on its enclosures (j - j/2 widens
// an interval each time).
hfc::Program loopModel() {
  hfc::CompileOptions opt;
  opt.loopCap = 64;
  const hfc::CompiledModel cm = hfc::compileSource(
      "widening(x[3], a[1]) { array c[3]; c = [0, 0, 0]; j = x[1] * x[1] + 2;"
      " while (j > 1) loop j = j - 0.5 * j; endloop;"
      " widening = hfSphere(x, c, 1) - 1e-30 * j; }",
      "widening.hf", opt);
  EXPECT_TRUE(cm.ok);
  return cm.program;
}

// The ray's parameter range inside the scene box (false when it misses the box).
bool clipToBox(const Scene& s, const float o[3], const float d[3], float& t0, float& t1) {
  t0 = 0.0f, t1 = INFINITY;
  for (int a = 0; a < 3; ++a) {
    float ta = (s.boxMin[a] - o[a]) / d[a], tb = (s.boxMax[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta), t1 = std::min(t1, tb);
  }
  return t0 <= t1;
}

TEST(SpanCull, OnlyTheHugeBoxPays) {
  int models = 0;
  for (const char* dir : {"/models/", "/models/stability/"})
    for (const auto& e : fs::directory_iterator(std::string(FREP_ASSETS_DIR) + dir)) {
      if (e.path().extension() != ".hf") continue;
      const Model m = load(dir, e.path().stem().string());
      EXPECT_EQ(pays(m.program, m.scene), e.path().stem() == "huge_box") << e.path();
      ++models;
    }
  EXPECT_GE(models, 20);
  // the huge box with a low step cap, or with a model that has a loop, does not
  const Model box = load("/models/stability/", "huge_box");
  EXPECT_TRUE(pays(box.program, box.scene));
  EXPECT_FALSE(pays(loopModel(), box.scene));
  Scene s = box.scene;
  s.method.maxSteps = 1000;
  EXPECT_FALSE(pays(box.program, s));
}

// Every sample of rays across the box evaluated (float batch evaluator) against the ranges
// cullRanges leaves: what it took out is never on the sought side, the first sample that is
// and the one before it stay, and on the huge box most samples go.
void checkRanges(const Model& m, const std::string& name, bool seekExit, double maxKeptShare) {
  const Scene& s = m.scene;
  std::vector<double> params = s.params;
  params.resize(std::max(m.program.aDim, 1), 0.0);
  std::vector<float> pf(params.begin(), params.end());
  hfc::IntervalEvaluator interval(m.program);
  hfc::BatchEvaluator batch(m.program);
  batch.setParams(pf);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const int maxSteps = s.method.maxSteps;
  const float step = s.method.step;
  long total = 0, kept = 0, rays = 0, found = 0;
  for (int r = 0; r < 200; ++r) {
    const float o[3] = {s.camera.eye.x, s.camera.eye.y, s.camera.eye.z};
    float d[3], len = 0;
    for (int a = 0; a < 3; ++a) d[a] = s.camera.target[a] + 1.5f * u(rng) - o[a];
    for (float c : d) len += c * c;
    for (float& c : d) c /= std::sqrt(len);
    float t0, t1;
    if (!clipToBox(s, o, d, t0, t1)) continue;
    const int last = hfc::lastSampleIndex(t0, t1, step, maxSteps);
    std::vector<float> xs(last + 1), ys(last + 1), zs(last + 1), f(last + 1);
    for (int k = 0; k <= last; ++k) {
      const float t = std::min(t0 + static_cast<float>(k) * step, t1);
      xs[k] = o[0] + t * d[0], ys[k] = o[1] + t * d[1], zs[k] = o[2] + t * d[2];
    }
    batch.eval(xs.data(), ys.data(), zs.data(), f.data(), last + 1);
    int ranges[2 * 16] = {0, last};
    const int n = hfc::cullRanges(interval, params, o, d, t0, t1, step, seekExit, ranges, 1, 16);
    std::vector<bool> keep(last + 1, false);
    for (int q = 0; q < n; ++q)
      for (int k = ranges[2 * q]; k <= ranges[2 * q + 1]; ++k) keep[k] = true;
    int first = -1;
    for (int k = 0; k <= last && first < 0; ++k)
      if ((f[k] > 0.0f) != seekExit) first = k;
    // a removed sample is never on the sought side
    for (int k = 0; k <= (first < 0 ? last : first); ++k)
      EXPECT_TRUE(keep[k] || (f[k] > 0.0f) == seekExit) << name << " ray " << r << " k " << k;
    if (first >= 0) {
      EXPECT_TRUE(keep[first]) << name << " ray " << r << " first " << first;
      EXPECT_TRUE(first == 0 || keep[first - 1]) << name << " ray " << r << " first " << first;
      ++found;
    }
    total += last + 1;
    kept += std::count(keep.begin(), keep.end(), true);
    ++rays;
  }
  EXPECT_GT(rays, 150);
  EXPECT_GT(found, 20) << name;  // enough rays meet the surface
  EXPECT_LE(kept, maxKeptShare * total) << name << ": " << kept << " of " << total;
}

TEST(SpanCull, RangesLoseOnlyProvenSamplesOnTheHugeBox) {
  const Model m = load("/models/stability/", "huge_box");
  checkRanges(m, "huge_box", false, 0.05);
  // its complement: the camera inside the solid, an exit search towards the sphere's hole
  Model hole = m;
  hfc::CompiledModel cm = hfc::compileSource(
      "hole(x[3], a[1]) { array c[3]; c = [0, 0, 0]; hole = -hfSphere(x, c, 1); }", "hole.hf");
  ASSERT_TRUE(cm.ok);
  hole.program = cm.program;
  checkRanges(hole, "hole", true, 0.05);
}

TEST(SpanCull, RangesLoseOnlyProvenSamplesOnTheBenchmarkModels) {
  for (const char* name : {"cup", "metamorphosis", "fractal", "noise_csg"})
    checkRanges(load("/models/", name), name, false, 1.0);
}

// The primary rays of the huge box through the CPU's approx kernel, culling on and off.
TEST(SpanCull, CpuKernelHitsTheSameWithFarFewerPoints) {
  Model m = load("/models/stability/", "huge_box");
  Scene s = m.scene;
  s.width = s.height = 32;
  const CameraFrame cam = cameraFrame(s);
  std::vector<cpu::RayBatch> batches;
  for (int py = 0; py < s.height; ++py)
    for (int px = 0; px < s.width; px += cpu::kMaxLanes) {
      cpu::RayBatch b;
      for (int j = 0; j < cpu::kMaxLanes; ++j) {
        const Vec3 d = primaryDirection(cam, px + j, py, s.width, s.height);
        const float o[3] = {cam.eye.x, cam.eye.y, cam.eye.z}, dd[3] = {d.x, d.y, d.z};
        float t0, t1;
        if (!clipToBox(s, o, dd, t0, t1)) continue;
        const int i = b.n++;
        b.ox[i] = o[0], b.oy[i] = o[1], b.oz[i] = o[2];
        b.dx[i] = dd[0], b.dy[i] = dd[1], b.dz[i] = dd[2];
        b.t0[i] = t0, b.t1[i] = t1;
      }
      batches.push_back(b);
    }
  auto run = [&](bool cull, std::vector<cpu::RayBatch>& out) {
    cpu::ApproxKernel k(m.program);
    k.prepare(s.method, s.params);
    k.setSpanCull(cull);
    out = batches;
    for (cpu::RayBatch& b : out) k.intersect(b);
    return k.stats().points;
  };
  std::vector<cpu::RayBatch> plain, culled;
  const long plainPoints = run(false, plain), culledPoints = run(true, culled);
  int hits = 0;
  for (size_t q = 0; q < batches.size(); ++q)
    for (int i = 0; i < batches[q].n; ++i) {
      ASSERT_EQ(plain[q].hit[i], culled[q].hit[i]) << q << " " << i;
      EXPECT_EQ(plain[q].steps[i], culled[q].steps[i]);
      if (!plain[q].hit[i]) continue;
      ++hits;
      EXPECT_EQ(plain[q].t[i], culled[q].t[i]);
      EXPECT_EQ(plain[q].nx[i], culled[q].nx[i]);
      EXPECT_EQ(plain[q].nz[i], culled[q].nz[i]);
    }
  EXPECT_GT(hits, 32 * 32 / 5);
  EXPECT_LT(culledPoints * 10, plainPoints) << culledPoints << " against " << plainPoints;
}

// A GPU render of the program with its chain as made and with HF_SPAN_CULL taken out: the
// same image, bit for bit. Returns whether the chain had the define.
bool expectSameGpuImageWithAndWithout(const hfc::Program& program, const std::string& path,
                                      Scene s) {
  s.width = s.height = 48;
  s.method.method = Method::Approx;
  auto render = [&](bool strip, bool& saw) {
    GpuOptions o;
    o.glslHook = [&](hfc::GlslModel& g) {
      const std::string def = "#define HF_SPAN_CULL 1";
      const size_t at = g.code.find(def);
      saw = saw || at != std::string::npos;
      if (strip && at != std::string::npos) g.code.replace(at, def.size(), "");
    };
    RenderInfo info;
    return makeGpuRenderer(program, path, o)->render(s, info);
  };
  bool sawCulled = false, sawPlain = false;
  const Frame culled = render(false, sawCulled), plain = render(true, sawPlain);
  EXPECT_GT(test::hitPixels(culled), 48 * 48 / 5) << path;
  EXPECT_EQ(culled.hit, plain.hit) << path;
  EXPECT_EQ(culled.depth, plain.depth) << path;
  EXPECT_EQ(culled.normal, plain.normal) << path;
  EXPECT_EQ(culled.color, plain.color) << path;
  EXPECT_EQ(culled.steps, plain.steps) << path;
  return sawCulled;
}

// The GPU's chain carries HF_SPAN_CULL for the huge box only (not for a model with a loop in
// the same box), and draws the image the chain without it draws.
TEST(SpanCull, GpuImageIsTheSameWithAndWithout) {
  test::skipUnlessAvailable(test::backendNamed("gpu"));
  if (IsSkipped()) return;
  for (const char* name : {"huge_box", "sphere"}) {
    const Model m = load("/models/stability/", name);
    EXPECT_EQ(expectSameGpuImageWithAndWithout(m.program, m.path, m.scene),
              std::string(name) == "huge_box")
        << name;
  }
  const Model box = load("/models/stability/", "huge_box");
  EXPECT_FALSE(expectSameGpuImageWithAndWithout(loopModel(), "widening.hf", box.scene));
}

}  // namespace
}  // namespace frep
