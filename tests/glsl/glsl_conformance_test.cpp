// Every conformance model (FREP_SHARED_DIR/conformance/cases) through hfc::compileFile and
// emitGlsl: the code (all four forms) compiles and links in GL 4.5, and hf_value/hf_attrs
// agree with the reference answers (.expect) in float: relative 1e-4, or the CPU double
// evaluator's own float rounding where the model cancels catastrophically; hf_interval over a
// small box around each point encloses the reference value.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"
#include "hfc/glsl/glsl_emitter.h"
#include "tests/glsl/gl_harness.h"

namespace {

namespace fs = std::filesystem;
constexpr int kMaxInstrOnSoftware = 400;
using glsltest::GlHarness;

struct ExpectPoint {
  double x[4];
  double f;
  bool ok;
  std::vector<double> s;
};

bool readExpect(const fs::path& p, std::vector<ExpectPoint>* pts) {
  std::ifstream in(p);
  std::string line;
  if (!std::getline(in, line) || line.rfind("# object=", 0) != 0) return false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    ExpectPoint e;
    std::string f;
    int status = 0;
    ls >> e.x[0] >> e.x[1] >> e.x[2] >> e.x[3] >> f >> status;
    e.ok = status == 1;
    e.f = e.ok ? std::stod(f) : 0.0;
    double v;
    while (ls >> v) e.s.push_back(v);
    pts->push_back(e);
  }
  return true;
}

GlHarness& gl() {
  static GlHarness h;
  return h;
}

TEST(GlslConformance, EveryModelCompilesAndMatches) {
  const fs::path dir = fs::path(FREP_SHARED_DIR) / "conformance" / "cases";
  if (!fs::is_directory(dir)) GTEST_SKIP() << dir << " absent";
  if (!gl().ok()) GTEST_SKIP() << "no GL 4.5 context: " << gl().error();
  std::vector<fs::path> cases;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".hf") cases.push_back(e.path());
  std::sort(cases.begin(), cases.end());
  int models = 0, points = 0, frontEndRejects = 0, skippedLarge = 0;
  const bool software = gl().renderer().find("llvmpipe") != std::string::npos ||
                        gl().renderer().find("softpipe") != std::string::npos;
  const bool all = std::getenv("FREP_GLSL_ALL") != nullptr;
  for (const fs::path& hf : cases) {
    std::vector<ExpectPoint> expect;
    fs::path ex = hf;
    ex.replace_extension(".expect");
    if (!readExpect(ex, &expect)) continue;  // parse-error case
    SCOPED_TRACE(hf.filename().string());
    hfc::CompiledModel cm = hfc::compileFile(hf.string());
    if (!cm.ok) {
      ++frontEndRejects;  // the front end's tests own this
      continue;
    }
    const hfc::Program& prog = cm.program;
    hfc::GlslModel m = hfc::emitGlsl(prog);
    // llvmpipe needs minutes for the largest generated stress models (hundreds of pow/atan2):
    // they are emitted (above) but compiled only on request or on a hardware driver.
    if (static_cast<int>(prog.code.size()) > kMaxInstrOnSoftware && software && !all) {
      std::printf("%s: %zu instructions, not compiled on %s (FREP_GLSL_ALL=1 compiles it)\n",
                  hf.filename().c_str(), prog.code.size(), gl().renderer().c_str());
      ++skippedLarge;
      continue;
    }
    // points the GPU can take: 3 coordinates (x[4] models only where x4 = 0); at most 64
    std::vector<std::array<float, 3>> pts;
    std::vector<const ExpectPoint*> used;
    for (const ExpectPoint& e : expect) {
      if (!e.ok || (prog.xDim > 3 && e.x[3] != 0.0)) continue;
      if (static_cast<int>(pts.size()) == GlHarness::kMaxPoints) break;
      pts.push_back(
          {static_cast<float>(e.x[0]), static_cast<float>(e.x[1]), static_cast<float>(e.x[2])});
      used.push_back(&e);
    }
    if (pts.empty()) pts.push_back({0, 0, 0});
    std::vector<GlHarness::PointOut> out;
    std::string log;
    std::vector<float> params(std::max(prog.aDim, 1), 0.0f);
    ASSERT_TRUE(gl().evaluate(m, pts, params, 0.01f, &out, &log))
        << hfc::mapShaderLog(m, log, glsltest::evalShaderFirstLine());
    ++models;
    if (std::getenv("FREP_GLSL_VERBOSE"))
      std::printf("%s: %zu instructions, %zu GLSL lines\n", hf.filename().c_str(), prog.code.size(),
                  m.lineMap.size());
    // The float conditioning of each point: how far f moves when the point moves by one float
    // ulp (cancellation makes 1e-4 unreachable for any float evaluator).
    hfc::PointEvaluator cpu(prog);
    std::vector<double> dparams(prog.aDim, 0.0);
    for (size_t i = 0; i < used.size(); ++i) {
      const ExpectPoint& e = *used[i];
      ++points;
      if (std::isnan(e.f)) {  // e.g. mod(7, 0): NaN without an error in the reference
        EXPECT_FALSE(std::isfinite(out[i].value)) << "expected NaN, gpu " << out[i].value;
        continue;
      }
      double tol = 1e-4 * std::max(1.0, std::fabs(e.f));
      double xf[4] = {pts[i][0], pts[i][1], pts[i][2], e.x[3]};
      hfc::PointResult atF = cpu.eval(xf, dparams);
      if (atF.status == hfc::EvalStatus::Ok) tol += 100 * std::fabs(atF.value - e.f);
      EXPECT_LE(std::fabs(out[i].value - e.f), tol)
          << "at (" << e.x[0] << ", " << e.x[1] << ", " << e.x[2] << "): gpu " << out[i].value
          << ", reference " << e.f;
      // hf_interval over the box of half-width 0.01 around the point encloses f there
      EXPECT_TRUE(out[i].lo <= e.f && e.f <= out[i].hi)
          << "interval [" << out[i].lo << ", " << out[i].hi << "] misses " << e.f << " at ("
          << e.x[0] << ", " << e.x[1] << ", " << e.x[2] << ")";
      for (size_t k = 0; k < std::min<size_t>(3, e.s.size()); ++k)
        EXPECT_LE(std::fabs(out[i].attrs[k] - e.s[k]), 1e-4 * std::max(1.0, std::fabs(e.s[k])))
            << "s[" << k + 1 << "] at (" << e.x[0] << ", " << e.x[1] << ", " << e.x[2] << ")";
    }
  }
  std::printf(
      "%d models, %d points checked on %s; %d rejected by the front end, %d large ones "
      "not compiled\n",
      models, points, gl().renderer().c_str(), frontEndRejects, skippedLarge);
  EXPECT_GE(models + skippedLarge, 70);  // 72 value cases in the corpus of 90
}

}  // namespace
