// The emitted GLSL compiled in a real GL 4.5 context (EGL surfaceless on Mesa, EGL device on
// NVIDIA): hf_value, hf_attrs, hf_gradient and hf_interval at a set of points, against the
// CPU PointEvaluator (double): values and attributes within 1e-4 relative (plus the width of
// hf_interval(p, p), which bounds float cancellation and must enclose the value), gradients
// against central differences, intervals enclosing the values sampled over their box; for the
// hand-built programs and every assets/models/*.hf. Also: the loop
// cap, and a driver error in a deliberately broken shader mapped to its .hf line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"
#include "hfc/glsl/glsl_emitter.h"
#include "tests/glsl/gl_harness.h"
#include "tests/glsl/test_programs.h"

namespace {

using glsltest::GlHarness;
using Pt = std::array<float, 3>;

GlHarness& gl() {
  static GlHarness h;
  return h;
}

#define REQUIRE_GL()                                                       \
  do {                                                                     \
    if (!gl().ok()) GTEST_SKIP() << "no GL 4.5 context: " << gl().error(); \
  } while (0)

std::vector<Pt> testPoints(int n, unsigned seed, float range) {
  std::vector<Pt> pts;
  unsigned s = seed;
  auto rnd = [&] {
    s = s * 1664525u + 1013904223u;
    return (static_cast<float>(s >> 8) / 16777216.0f * 2.0f - 1.0f) * range;
  };
  for (int i = 0; i < n; ++i) pts.push_back({rnd(), rnd(), rnd()});
  return pts;
}

bool near(double got, double want, double rel) {
  return std::fabs(got - want) <= rel * std::max(1.0, std::fabs(want));
}

struct Ref {
  explicit Ref(const hfc::Program& p, std::vector<double> params)
      : eval(p), params(std::move(params)) {}
  hfc::PointResult at(double x, double y, double z) const {
    const double pt[3] = {x, y, z};
    return eval.eval(pt, params);
  }
  hfc::PointEvaluator eval;
  std::vector<double> params;
};

// Checks every form of one program at the points.
void checkProgram(const hfc::Program& prog, const std::vector<double>& params,
                  const std::vector<Pt>& pts, float h, const std::string& name) {
  SCOPED_TRACE(name);
  hfc::GlslModel m = hfc::emitGlsl(prog);
  std::vector<GlHarness::PointOut> out;
  std::string log;
  std::vector<float> fparams(params.begin(), params.end());
  ASSERT_TRUE(gl().evaluate(m, pts, fparams, h, &out, &log))
      << hfc::mapShaderLog(m, log, glsltest::evalShaderFirstLine());
  Ref ref(prog, params);
  int checked = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    const double x = pts[i][0], y = pts[i][1], z = pts[i][2];
    hfc::PointResult r = ref.at(x, y, z);
    if (r.status != hfc::EvalStatus::Ok) continue;
    ++checked;
    const GlHarness::PointOut& o = out[i];
    // float cancellation (R-functions of large operands) is bounded by the point interval
    const double slack = std::max(0.0, static_cast<double>(o.hi0) - o.lo0);
    EXPECT_LE(o.lo0, r.value + 1e-6 * std::max(1.0, std::fabs(r.value)));
    EXPECT_GE(o.hi0, r.value - 1e-6 * std::max(1.0, std::fabs(r.value)));
    EXPECT_LE(std::fabs(o.value - r.value), 1e-4 * std::max(1.0, std::fabs(r.value)) + slack)
        << "value at " << x << "," << y << "," << z << ": gpu " << o.value << " cpu " << r.value;
    for (size_t k = 0; k < std::min<size_t>(3, r.attrs.size()); ++k)
      EXPECT_TRUE(near(o.attrs[k], r.attrs[k], 1e-4))
          << "s[" << k + 1 << "] gpu " << o.attrs[k] << " cpu " << r.attrs[k];
    // gradient: value and central differences of the double evaluator
    EXPECT_LE(std::fabs(o.gradient[3] - r.value), 1e-4 * std::max(1.0, std::fabs(r.value)) + slack)
        << "gradient's value";
    const double d = 1e-5;
    for (int a = 0; a < 3; ++a) {
      double e[3] = {0, 0, 0};
      e[a] = d;
      double fp = ref.at(x + e[0], y + e[1], z + e[2]).value;
      double fm = ref.at(x - e[0], y - e[1], z - e[2]).value;
      double g = (fp - fm) / (2 * d);
      EXPECT_TRUE(near(o.gradient[a], g, 2e-4)) << "d/dx" << a + 1 << " at " << x << "," << y << ","
                                                << z << ": gpu " << o.gradient[a] << " cpu " << g;
    }
    // interval: encloses f over the box (5^3 samples, corners included)
    EXPECT_LE(o.lo, o.hi);
    for (int a = 0; a < 5; ++a)
      for (int b = 0; b < 5; ++b)
        for (int c = 0; c < 5; ++c) {
          double sx = x - h + a * h / 2, sy = y - h + b * h / 2, sz = z - h + c * h / 2;
          hfc::PointResult s = ref.at(sx, sy, sz);
          if (s.status != hfc::EvalStatus::Ok) continue;
          ASSERT_TRUE(o.lo <= s.value && s.value <= o.hi)
              << "interval [" << o.lo << ", " << o.hi << "] around " << x << "," << y << "," << z
              << " misses f(" << sx << "," << sy << "," << sz << ") = " << s.value;
        }
  }
  EXPECT_GT(checked, static_cast<int>(pts.size()) / 2);
}

TEST(GlslGl, ContextIsGl45) {
  REQUIRE_GL();
  std::printf("GL_RENDERER: %s\n", gl().renderer().c_str());
  std::string log;
  EXPECT_NE(
      gl().compileFragment("#version 450 core\nout vec4 c; void main() { c = vec4(1.0); }\n", &log),
      0u)
      << log;
}

TEST(GlslGl, HandBuiltProgramsMatchTheCpu) {
  REQUIRE_GL();
  for (const glsltest::TestProgram& t : glsltest::allPrograms())
    checkProgram(t.program, t.params, testPoints(48, 7u, 0.9f), 0.05f, t.name);
}

// The benchmark models of assets/models.
TEST(GlslGl, AssetModelsMatchTheCpu) {
  REQUIRE_GL();
  const std::filesystem::path dir = std::filesystem::path(FREP_SOURCE_DIR) / "assets/models";
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir << " is missing";
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".hf") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    hfc::CompiledModel cm = hfc::compileFile(f.string());
    ASSERT_TRUE(cm.ok) << f;
    std::vector<double> params(std::max(cm.program.aDim, 1), 0.0);
    checkProgram(cm.program, params, testPoints(32, 11u, 4.0f), 0.02f, f.filename().string());
  }
  EXPECT_GE(files.size(), 5u) << "the benchmark models in " << dir;
}

TEST(GlslGl, IntervalIsTightOnASphere) {
  REQUIRE_GL();
  glsltest::TestProgram t = glsltest::sphereProgram();
  std::vector<GlHarness::PointOut> out;
  std::string log;
  ASSERT_TRUE(
      gl().evaluate(hfc::emitGlsl(t.program), {{0.5f, 0.5f, 0.5f}}, {1.5f}, 0.01f, &out, &log))
      << log;
  // f = 2.25 - |p|^2 over [0.49, 0.51]^3: [2.25 - 3*0.51^2, 2.25 - 3*0.49^2]
  EXPECT_NEAR(out[0].lo, 2.25 - 3 * 0.51 * 0.51, 1e-4);
  EXPECT_NEAR(out[0].hi, 2.25 - 3 * 0.49 * 0.49, 1e-4);
}

TEST(GlslGl, LoopCapEndsTheLoopAndIsReported) {
  REQUIRE_GL();
  hfc::GlslOptions o;
  o.loopCap = 50;
  hfc::GlslModel m = hfc::emitGlsl(glsltest::endlessProgram().program, o);
  std::vector<GlHarness::PointOut> out;
  std::string log;
  ASSERT_TRUE(gl().evaluate(m, {{0.25f, 0.0f, 0.0f}}, {}, 0.1f, &out, &log)) << log;
  EXPECT_TRUE(std::isnan(out[0].value));  // a capped evaluation has no value
  EXPECT_TRUE(out[0].capHit);
  EXPECT_LE(out[0].lo, 50.0f - 0.35f);
  EXPECT_GE(out[0].hi, 50.0f - 0.15f);
}

TEST(GlslGl, DriverErrorIsMappedToTheHfLine) {
  REQUIRE_GL();
  hfc::GlslModel m = hfc::emitGlsl(glsltest::controlProgram().program);
  // break the first GLSL line generated from .hf line 9
  std::string broken;
  size_t start = 0;
  bool done = false;
  for (size_t i = 0; i < m.lineMap.size(); ++i) {
    size_t end = m.code.find('\n', start);
    std::string line = m.code.substr(start, end - start);
    if (!done && m.lineMap[i] == 9) {
      line += " hf_no_such_function(1.0);";
      done = true;
    }
    broken += line + "\n";
    start = end + 1;
  }
  ASSERT_TRUE(done);
  m.code = broken;
  std::string log;
  EXPECT_EQ(gl().compileFragment(glsltest::evalShaderSource(m), &log), 0u);
  std::string mapped = hfc::mapShaderLog(m, log, glsltest::evalShaderFirstLine());
  EXPECT_NE(mapped.find("control.hf:9:"), std::string::npos) << "log:\n"
                                                             << log << "\nmapped:\n"
                                                             << mapped;
}

// R-functions of one large and one small operand keep the small one's digits in the value and
// gradient forms (the naive a + b + sqrt(a^2 + b^2) quantises f near a surface that is united
// with a far-away piece to the larger operand's rounding error, 2^-10 at 8000).
TEST(GlslGl, RFunctionsKeepTheSmallOperandsDigits) {
  REQUIRE_GL();
  const std::vector<Pt> pts = {{-8000.f, 1e-3f, 0.f},  {-8000.f, -1e-3f, 0.f},
                               {8000.f, 3.7e-4f, 0.f}, {8000.f, -2.2e-5f, 0.f},
                               {1e-3f, -3.0e5f, 0.f},  {-1e-3f, 3.0e5f, 0.f},
                               {-1.5f, 0.25f, 0.f},    {2.5f, -0.75f, 0.f}};
  for (hfc::Op op : {hfc::Op::ROr, hfc::Op::RAnd, hfc::Op::RSub}) {
    hfc::Program p;
    hfc::Builder b(p);
    p.xDim = 3;
    const int xs = b.newArray("x", 3, hfc::SlotRole::X);
    for (int i = 0; i < 3; ++i) b.store(xs + i, b.input(i));
    p.result = b.binary(op, b.load(xs), b.load(xs + 1));
    std::vector<GlHarness::PointOut> out;
    std::string log;
    hfc::GlslModel m = hfc::emitGlsl(p);
    ASSERT_TRUE(gl().evaluate(m, pts, {}, 0.01f, &out, &log)) << log;
    for (size_t i = 0; i < pts.size(); ++i) {
      const long double a = pts[i][0], c = pts[i][1], r = std::sqrt(a * a + c * c);
      const long double want = op == hfc::Op::ROr    ? a + c + r
                               : op == hfc::Op::RAnd ? a + c - r
                                                     : a - c - r;
      // a few roundings of the result itself (GLSL allows sqrt and division some ulps)
      const double allowed = 16 * std::ldexp(1.0, -23) * std::fabs(static_cast<double>(want));
      EXPECT_LE(std::fabs(out[i].value - want), allowed)
          << hfc::opInfo(op).name << "(" << a << ", " << c << "): value " << out[i].value;
      EXPECT_LE(std::fabs(out[i].gradient[3] - want), allowed)
          << hfc::opInfo(op).name << "(" << a << ", " << c << "): gradient's value "
          << out[i].gradient[3];
    }
  }
}

}  // namespace
