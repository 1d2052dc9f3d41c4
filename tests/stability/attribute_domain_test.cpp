// An attribute with no value leaves the surface (docs/ray_methods.md, "Run-time domain
// errors"): on a sphere whose colour is s[1] = sqrt(-x[1]), the reference mode, the CPU's
// approximate and interval methods draw the whole sphere, and the half with x > 0 has a NaN
// colour, counted. The value program (hfc/eval/value_program.h) that gives f its value there.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cpu/cpu_renderer.h"
#include "hfc/eval/evaluators.h"
#include "hfc/eval/value_program.h"
#include "tests/renderer/assets.h"
#include "tests/stability/hit_pixels.h"

namespace frep {
namespace {

const char* const kSphere =
    "m(x[3], a[1], s[3]) { s[1] = sqrt(-x[1]); s[2] = 0.5; s[3] = 0.5; "
    "m = 16 - x[1]^2 - x[2]^2 - x[3]^2; }";

Scene scene(Method m) {
  Scene s;
  s.width = s.height = 48;
  s.boxMin = {-5, -5, -5};
  s.boxMax = {5, 5, 5};
  s.method.method = m;
  return s;
}

TEST(AttributeDomain, ValueProgramGivesFItsValue) {
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(test::compileText(kSphere, p, &err)) << err;
  const std::vector<double> x = {1, 0, 0}, a = {0};
  hfc::PointEvaluator full(p), value(hfc::valueProgram(p));
  EXPECT_EQ(full.eval(x, a).status, hfc::EvalStatus::DomainError);
  const hfc::PointResult r = value.eval(x, a);
  ASSERT_EQ(r.status, hfc::EvalStatus::Ok) << r.error;
  EXPECT_EQ(r.value, 15);
  hfc::GradientEvaluator grad(hfc::valueProgram(p));
  EXPECT_EQ(grad.eval(x, a).status, hfc::EvalStatus::Ok);
  // Where f reads the attribute, its error is f's.
  hfc::Program q;
  ASSERT_TRUE(test::compileText(
      "m(x[3], a[1], s[1]) { s[1] = sqrt(-x[1]); m = s[1] + 16 - x[1]^2 - x[2]^2; }", q, &err))
      << err;
  EXPECT_EQ(hfc::PointEvaluator(hfc::valueProgram(q)).eval(x, a).status,
            hfc::EvalStatus::DomainError);
  // An unused value with an error that feeds no attribute stays strict.
  hfc::Program u;
  ASSERT_TRUE(test::compileText(
      "m(x[3], a[1]) { t = sqrt(-x[1]); m = 16 - x[1]^2 - x[2]^2 - x[3]^2; }", u, &err))
      << err;
  EXPECT_EQ(hfc::PointEvaluator(hfc::valueProgram(u)).eval(x, a).status,
            hfc::PointEvaluator(u).eval(x, a).status);
}

TEST(AttributeDomain, ReferenceDrawsTheSurfaceWithNaNColours) {
  hfc::Program p;
  std::string err;
  ASSERT_TRUE(test::compileText(kSphere, p, &err)) << err;
  RenderInfo fi;
  const Frame fl = makeCpuRenderer(p, CpuOptions{})->render(scene(Method::Approx), fi);
  ASSERT_GT(test::hitPixels(fl), 48 * 48 / 10);
  ASSERT_GT(fi.nonFiniteSamples, test::hitPixels(fl) / 4);  // the half with x > 0
  CpuOptions ref;
  ref.reference = true;
  RenderInfo ri;
  const Frame r = makeCpuRenderer(p, ref)->render(scene(Method::Approx), ri);
  EXPECT_EQ(test::hitPixels(r), test::hitPixels(fl)) << "reference against the CPU's float approx";
  EXPECT_EQ(ri.nonFiniteSamples, fi.nonFiniteSamples);
  RenderInfo ii;
  const Frame iv = makeCpuRenderer(p, CpuOptions{})->render(scene(Method::Interval), ii);
  EXPECT_EQ(test::hitPixels(iv), test::hitPixels(fl)) << "CPU interval (double point values)";
}

}  // namespace
}  // namespace frep
