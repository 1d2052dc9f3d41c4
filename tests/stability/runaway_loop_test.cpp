// Runaway loops capped at once (hfc/passes/cap_runaway_loops.cpp, docs/ray_methods.md "Loop
// caps"): the pass rewrites a loop that runs to its cap whenever its first test is true (an
// invariant condition; a counter that cannot reach its bound within the cap) and leaves every
// other loop alone; the point, batch, interval and GLSL paths give the rewritten loop the
// result of running to the cap (no value, the loop-cap status); the search work per ray stays
// within that of a plain sphere on both backends, for the approximate and interval methods.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "app/compare.h"
#include "cpu/cpu_renderer.h"
#include "hfc/batch/batch_evaluator.h"
#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"
#include "hfc/glsl/glsl_emitter.h"
#include "tests/renderer/backend.h"

namespace frep::test {
namespace {

// The stability suite's runaway loop: never ends for x > 0 (its condition does not change).
const char* const kInvariant =
    "m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; i = 0; while (x[1] > 0) loop i = i + 1; "
    "endloop; m = hfSphere(x, c, 4) - 0 * i; }";
// A counted loop whose bound is far past the cap, before a sphere: capped everywhere.
const char* const kCounted =
    "m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; i = 0; while (i < 1000000000) loop i = i + 1; "
    "endloop; m = hfSphere(x, c, 4) - 0 * i; }";

hfc::Program compile(const std::string& src, bool optimize = true) {
  hfc::CompileOptions o;
  o.optimize = optimize;
  hfc::CompiledModel m = hfc::compileSource(src, "loop.hf", o);
  EXPECT_TRUE(m.ok) << src;
  return m.program;
}

// The loops of p: their count, and how many are capped at once with an empty body.
struct Loops {
  int count = 0, cappedAtOnce = 0;
};
Loops loopsOf(const hfc::Program& p) {
  Loops l;
  for (size_t i = 0; i < p.code.size(); ++i) {
    if (p.code[i].op != hfc::Op::Loop) continue;
    ++l.count;
    if (!hfc::loopCappedAtOnce(p.code[i])) continue;
    size_t k = i + 1;
    while (k < p.code.size() && p.code[k].op != hfc::Op::LoopTest) ++k;
    if (k + 1 < p.code.size() && p.code[k + 1].op == hfc::Op::EndLoop) ++l.cappedAtOnce;
  }
  return l;
}

hfc::EvalStatus pointStatus(const hfc::Program& p, double x, double y, double z,
                            std::string* error = nullptr) {
  hfc::PointEvaluator e(p);
  const double pt[3] = {x, y, z}, a[1] = {0};
  hfc::PointResult r = e.eval(pt, a);
  if (error) *error = r.error;
  return r.status;
}

TEST(RunawayLoopPass, RewritesLoopsThatRunToTheCap) {
  const std::string more[] = {
      // a counter whose trip count (150000) passes the cap (100000)
      "m(x[3], a[1]) { i = 0; while (i < 150000) loop i = i + 1; endloop; m = x[1] - 0 * i; }",
      // counting down by 2 from 10
      "m(x[3], a[1]) { i = 10; while (i > -1000000000) loop i = i - 2; endloop; m = x[1] + i; }",
      // the bound on the left
      "m(x[3], a[1]) { i = 0; while (1e9 > i) loop i = 1 + i; endloop; m = x[1] - 0 * i; }",
      // an invariant condition from a parameter and a variable the body does not assign
      "m(x[3], a[1]) { k = 2; i = 0; while (a[1] + k > 1) loop i = i + x[2]; endloop; "
      "m = x[1] - 0 * i; }"};
  for (const std::string& src : {std::string(kInvariant), std::string(kCounted)}) {
    const Loops l = loopsOf(compile(src));
    EXPECT_EQ(l.count, 1) << src;
    EXPECT_EQ(l.cappedAtOnce, 1) << src;
  }
  for (const std::string& src : more) {
    const Loops l = loopsOf(compile(src));
    EXPECT_EQ(l.count, 1) << src;
    EXPECT_EQ(l.cappedAtOnce, 1) << src;
    EXPECT_EQ(pointStatus(compile(src), 1, 2, 3), hfc::EvalStatus::LoopCap) << src;
  }
}

TEST(RunawayLoopPass, LeavesOtherLoopsAlone) {
  struct Case {
    const char* src;
    hfc::EvalStatus status;  // at x = (2.5, 1, 1)
  };
  const Case cases[] = {
      // the counter ends within the cap
      {"m(x[3], a[1]) { i = 0; while (i < 90000) loop i = i + 1; endloop; m = x[1] - i; }",
       hfc::EvalStatus::Ok},
      // the body assigns what the condition reads
      {"m(x[3], a[1]) { i = 0; while (x[1] - i > 0) loop i = i + 1; endloop; m = 4 - i; }",
       hfc::EvalStatus::Ok},
      // the body can fail first (division by zero at i = 5): a domain error, not the cap
      {"m(x[3], a[1]) { i = 0; j = 0; while (x[1] > 0) loop i = i + 1; j = 1 / (i - 5); "
       "endloop; m = x[2] - 0 * j; }",
       hfc::EvalStatus::DomainError},
      // a step that is not an integer: no proof, so the loop runs (and meets the cap)
      {"m(x[3], a[1]) { i = 0; while (i < 1e9) loop i = i + 0.1; endloop; m = x[1] - 0 * i; }",
       hfc::EvalStatus::LoopCap},
      // the body stores an attribute: a capped evaluation keeps the loop's last s[]
      {"m(x[3], a[1]) { while (x[1] > 0) loop s[1] = s[1] + 1; endloop; m = x[2]; }",
       hfc::EvalStatus::LoopCap}};
  for (const Case& c : cases) {
    const hfc::Program p = compile(c.src);
    EXPECT_EQ(loopsOf(p).cappedAtOnce, 0) << c.src;
    EXPECT_EQ(pointStatus(p, 2.5, 1, 1), c.status) << c.src;
    EXPECT_EQ(pointStatus(compile(c.src, false), 2.5, 1, 1), c.status) << c.src;
  }
}

// The rewritten loop means what the loop meant: at each point the point evaluator gives the
// unoptimised program's status (and value where there is one), the message names the cap,
// the batch evaluator the loop-cap NaN exactly there, the interval evaluator the whole line
// over a box that meets them.
TEST(RunawayLoopPass, EveryEvaluatorGivesTheCappedResult) {
  for (const char* src : {kInvariant, kCounted}) {
    const hfc::Program opt = compile(src), plain = compile(src, false);
    ASSERT_EQ(loopsOf(opt).cappedAtOnce, 1);
    std::vector<float> xs, ys, zs;
    for (double x : {-3.0, -1.0, -0.25, 0.0, 0.25, 1.0, 3.0})
      for (double y : {-2.0, 0.5}) xs.push_back(x), ys.push_back(y), zs.push_back(1);
    hfc::PointEvaluator pe(opt), pp(plain);
    hfc::BatchEvaluator be(opt);
    std::vector<float> out(xs.size());
    be.eval(xs.data(), ys.data(), zs.data(), out.data(), static_cast<int>(xs.size()));
    bool anyCapped = false;
    for (size_t i = 0; i < xs.size(); ++i) {
      const double pt[3] = {xs[i], ys[i], zs[i]}, a[1] = {0};
      const hfc::PointResult ro = pe.eval(pt, a), rp = pp.eval(pt, a);
      ASSERT_EQ(ro.status, rp.status) << src << " at x = " << xs[i];
      const bool capped = ro.status == hfc::EvalStatus::LoopCap;
      anyCapped |= capped;
      if (capped) {
        EXPECT_EQ(ro.error, rp.error);
        EXPECT_NE(ro.error.find("cap 100000"), std::string::npos) << ro.error;
        EXPECT_TRUE(hfc::isLoopCapNaN(out[i])) << src << " batch at x = " << xs[i];
      } else {
        EXPECT_EQ(ro.value, rp.value);
        EXPECT_NEAR(out[i], ro.value, 1e-5) << src << " batch at x = " << xs[i];
      }
    }
    EXPECT_TRUE(anyCapped);
    EXPECT_EQ(be.loopCapHit(), anyCapped);
    hfc::IntervalEvaluator ie(opt);
    const hfc::Interval across[3] = {{-1, 1}, {-1, 1}, {-1, 1}};
    const hfc::Interval r = ie.eval(across, std::vector<double>{0});
    EXPECT_TRUE(std::isinf(r.lo) && std::isinf(r.hi)) << src << ": the whole line";
  }
  // Where the invariant loop is not entered, the interval is the sphere's.
  hfc::IntervalEvaluator ie(compile(kInvariant));
  const hfc::Interval left[3] = {{-2, -1}, {-1, 1}, {-1, 1}};
  const hfc::Interval r = ie.eval(left, std::vector<double>{0});
  EXPECT_TRUE(std::isfinite(r.lo) && std::isfinite(r.hi));
}

// The GLSL runs the capped loop's test once: every loop it emits has a bound of 0 bodies (the
// default cap of 100000 appears nowhere), in the value, gradient and interval forms.
TEST(RunawayLoopPass, GlslRunsOneTest) {
  for (const char* src : {kInvariant, kCounted}) {
    const hfc::GlslModel g = hfc::emitGlsl(compile(src), hfc::GlslOptions{});
    const std::regex bound("for \\(int it[0-9]+ = 0; it[0-9]+ <= ([0-9]+);");
    int loops = 0;
    for (auto it = std::sregex_iterator(g.code.begin(), g.code.end(), bound);
         it != std::sregex_iterator(); ++it) {
      ++loops;
      EXPECT_EQ((*it)[1].str(), "0") << src;
    }
    EXPECT_GE(loops, 3) << src;
    EXPECT_EQ(g.code.find("100000"), std::string::npos) << src;
  }
}

// Search work per ray, from the steps layer (sign-search steps, interval pops), summed over
// the image.
double totalSteps(const Frame& f) {
  double n = 0;
  for (float s : f.steps) n += std::fabs(s);
  return n;
}

Scene sceneFor(Method m) {
  Scene s;
  s.width = s.height = 32;
  s.boxMin = {-5, -5, -5};
  s.boxMax = {5, 5, 5};
  s.method.method = m;
  s.method.prune = false;  // per-cell tapes count capped calls, not rays
  return s;
}

class RunawayLoopRender : public BackendTest {};

// On each backend, per method: the rays a runaway loop ends cost no more search work than a
// plain sphere's rays (the loop's ray ends at its first capped point), so the whole image's
// steps stay within twice the sphere's.
TEST_P(RunawayLoopRender, SearchWorkWithinTheSpheres) {
  const hfc::Program sphere =
      compile("m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; m = hfSphere(x, c, 4); }");
  for (Method m : {Method::Approx, Method::Interval}) {
    const Scene s = sceneFor(m);
    const double base = totalSteps(render(sphere, s));
    ASSERT_GT(base, 0);
    for (const char* src : {kInvariant, kCounted}) {
      RenderInfo info;
      const Frame f = render(compile(src), s, &info);
      EXPECT_GT(info.loopCapHits, 0) << src;
      EXPECT_LE(totalSteps(f), 2 * base) << src << " " << hfc::rayMethodName(m);
    }
  }
}

FREP_INSTANTIATE_FOR_BACKENDS(RunawayLoopRender);

// Both backends agree on the mask for both loops and both search methods, and with the
// approximate method end the same rays at the cap (the GPU's interval count also takes in
// pixels whose enclosures met the cap, docs/ray_methods.md).
TEST(RunawayLoopBackends, SameRaysEndedOnBothBackends) {
  skipUnlessAvailable(backendNamed("gpu"));
  if (testing::Test::IsSkipped()) return;
  for (const char* src : {kInvariant, kCounted}) {
    const hfc::Program p = compile(src);
    for (Method m : {Method::Approx, Method::Interval}) {
      const Scene s = sceneFor(m);
      RenderInfo gi, ci;
      const Frame g = backendNamed("gpu").make(p, "loop.hf")->render(s, gi);
      const Frame c = makeCpuRenderer(p, CpuOptions{})->render(s, ci);
      const std::string what = std::string(src) + " " + hfc::rayMethodName(m);
      EXPECT_GT(ci.loopCapHits, 0) << what;
      if (m == Method::Approx) {
        EXPECT_EQ(gi.loopCapHits, ci.loopCapHits) << what;
      }
      CompareResult r = compareFrames(g, c, CompareThresholds{});
      EXPECT_EQ(r.maskDiff - r.maskDiffSilhouette, 0) << what;
    }
  }
}

// A loop that runs exactly its cap's iterations and ends at the test after them is not
// capped, on either backend (the GLSL made that last test too late, and capped it).
TEST(RunawayLoopBackends, ALoopEndingAtTheTestAfterItsCapIsNotCapped) {
  skipUnlessAvailable(backendNamed("gpu"));
  if (testing::Test::IsSkipped()) return;
  hfc::CompileOptions o;
  o.loopCap = 10;
  // the bound a[1] = 10 is unknown at compile time: the loop is neither unrolled nor capped
  hfc::CompiledModel cm = hfc::compileSource(
      "m(x[3], a[1]) { array c[3]; c = [0, 0, 0]; i = 0; while (i < a[1]) loop i = i + 1; "
      "endloop; m = hfSphere(x, c, i - 6); }",
      "loop.hf", o);
  ASSERT_TRUE(cm.ok);
  ASSERT_EQ(loopsOf(cm.program).count, 1);
  ASSERT_EQ(loopsOf(cm.program).cappedAtOnce, 0);
  Scene s = sceneFor(Method::Approx);
  s.params = {10};
  RenderInfo gi, ci;
  const Frame g = backendNamed("gpu").make(cm.program, "loop.hf")->render(s, gi);
  const Frame c = makeCpuRenderer(cm.program, CpuOptions{})->render(s, ci);
  long hits = 0;
  for (float h : c.hit) hits += h != 0.0f;
  EXPECT_GT(hits, 100);  // the sphere of radius i - 6 = 4
  EXPECT_EQ(ci.loopCapHits, 0);
  EXPECT_EQ(gi.loopCapHits, 0);
  CompareResult r = compareFrames(g, c, CompareThresholds{});
  EXPECT_EQ(r.maskDiff - r.maskDiffSilhouette, 0);
}

}  // namespace
}  // namespace frep::test
