// hfLib through the real compiler (compileSource): space maps rewrite x in place, arrays are
// passed by reference, the Perlin deviation is announced as a warning, library compile
// errors become diagnostics, and the x-size sentinel reaches the model value.
#include <gtest/gtest.h>

#include <cmath>

#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"

namespace {

hfc::CompiledModel compile(const std::string& src) { return hfc::compileSource(src, "lib.hf"); }

double eval(const hfc::CompiledModel& m, std::vector<double> x, std::vector<double> a = {0}) {
  hfc::PointEvaluator ev(m.program);
  hfc::PointResult r = ev.eval(x, a);
  EXPECT_EQ(r.status, hfc::EvalStatus::Ok) << r.error;
  return r.value;
}

bool hasDiag(const hfc::CompiledModel& m, hfc::Diagnostic::Severity s, const std::string& text) {
  for (const hfc::Diagnostic& d : m.diagnostics)
    if (d.severity == s && d.message.find(text) != std::string::npos) return true;
  return false;
}

TEST(LibCompile, SpaceMapRewritesX) {
  auto m = compile("my_model(x[3], a[1]) { d = hfShift3D(x, 10, 0, 0); my_model = x[1] + d; }");
  ASSERT_TRUE(m.ok);
  EXPECT_DOUBLE_EQ(eval(m, {3, 0, 0}), 3 - 10 + 1);
}

TEST(LibCompile, RotatedLocalArrayFeedsAPrimitive) {
  auto m = compile(
      "my_model(x[3], a[1]) { array xt[3], c[3]; xt[1] = x[1]; xt[2] = x[2]; xt[3] = x[3];"
      " c = [2, 0, 0]; d = hfRotate3DZ(xt, a[1]); my_model = hfSphere(xt, c, 1); }");
  ASSERT_TRUE(m.ok);
  double th = 0.7, px = 1.5, py = -0.4, pz = 0.3;
  double xr = px * std::cos(th) + py * std::sin(th), yr = -px * std::sin(th) + py * std::cos(th);
  double want = 1 - (xr - 2) * (xr - 2) - yr * yr - pz * pz;
  EXPECT_NEAR(eval(m, {px, py, pz}, {th}), want, 1e-12);
}

TEST(LibCompile, SentinelForTwoDimensionalX) {
  auto m =
      compile("my_model(x[2], a[1]) { array c[3]; c = [0, 0, 0]; my_model = hfSphere(x, c, 1); }");
  ASSERT_TRUE(m.ok);
  EXPECT_EQ(eval(m, {0.1, 0.2}), -1111111111111.0);
}

TEST(LibCompile, PerlinDeviationWarning) {
  auto m = compile("my_model(x[3], a[1]) { my_model = hfA_NoiseP(x); }");
  ASSERT_TRUE(m.ok);
  EXPECT_TRUE(hasDiag(m, hfc::Diagnostic::Severity::Warning, "srand"));
}

TEST(LibCompile, LibraryErrorsAreDiagnostics) {
  auto shortArray =
      compile("my_model(x[3], a[1]) { array c[2]; c = [0, 0]; my_model = hfSphere(x, c, 1); }");
  EXPECT_FALSE(shortArray.ok);
  EXPECT_TRUE(hasDiag(shortArray, hfc::Diagnostic::Severity::Error, "'c'"));
  auto zeroSeg = compile(
      "my_model(x[3], a[1]) { array b[3], e[3], w[1]; b = [1, 1, 1]; e = [1, 1, 1]; w = [1];"
      " my_model = hfConvLine(x, b, e, w, 0.1); }");
  EXPECT_FALSE(zeroSeg.ok);
  EXPECT_TRUE(hasDiag(zeroSeg, hfc::Diagnostic::Severity::Error, "same coordinate"));
}

TEST(LibCompile, AttributesThroughS) {
  auto m = compile(
      "my_model(x[3], a[1], s[3]) { f = 1 - x[1]*x[1]; d = hfA_SetColor(f, s, 1, 0.5, 0); my_model "
      "= f; }");
  ASSERT_TRUE(m.ok);
  hfc::PointEvaluator ev(m.program);
  std::vector<double> a = {0};
  std::vector<double> in = {0.5, 0, 0}, out = {2, 0, 0};
  EXPECT_EQ(ev.eval(in, a).attrs, (std::vector<double>{1, 0.5, 0}));
  EXPECT_EQ(ev.eval(out, a).attrs, (std::vector<double>{0, 0, 0}));
}

}  // namespace
