// Agreement of the evaluators and passes on the real conformance models (skipped when
// FREP_SHARED_DIR/conformance/cases is absent): optimised = unoptimised point values (and
// errors), the evaluation tape (prepareEvaluationTape) agrees where the point value is
// defined, the interval result contains the point values over small boxes around the sample
// points, and the gradient matches central differences where the model is smooth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"
#include "hfc/passes/passes.h"

namespace hfc {
namespace {

namespace fs = std::filesystem;

struct ModelCase {
  std::string name;
  fs::path hf;
  std::vector<std::vector<double>> points;
};

std::vector<ModelCase> loadCases() {
  std::vector<ModelCase> out;
  fs::path dir = fs::path(FREP_SHARED_DIR) / "conformance" / "cases";
  if (!fs::is_directory(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".hf") continue;
    fs::path ex = e.path();
    ex.replace_extension(".expect");
    std::ifstream in(ex);
    std::string line;
    if (!std::getline(in, line) || line.rfind("parse-error", 0) == 0) continue;
    ModelCase c{e.path().stem().string(), e.path(), {}};
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream ls(line);
      std::vector<double> x(4);
      for (double& v : x) ls >> v;
      c.points.push_back(x);
    }
    out.push_back(std::move(c));
  }
  std::sort(out.begin(), out.end(),
            [](const ModelCase& a, const ModelCase& b) { return a.name < b.name; });
  return out;
}

bool close(double a, double b, double rel) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::fabs(a - b) <= rel * std::max(1.0, std::fabs(b));
}

struct Counts {
  int models = 0, intervalChecks = 0, gradientChecks = 0;
};

void checkModels(const std::vector<ModelCase>& cases, Counts& n) {
  int& models = n.models;
  int& intervalChecks = n.intervalChecks;
  int& gradientChecks = n.gradientChecks;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const ModelCase& c : cases) {
    SCOPED_TRACE(c.name);
    CompileOptions raw;
    raw.optimize = false;
    CompiledModel m0 = compileFile(c.hf.string(), raw);
    CompiledModel m1 = compileFile(c.hf.string());
    if (!m0.ok || !m1.ok) continue;
    ++models;
    const Program& p0 = m0.program;
    Program tape = m1.program;
    prepareEvaluationTape(tape);
    ASSERT_EQ(verifyProgram(m1.program), "");
    ASSERT_EQ(verifyProgram(tape), "");
    if (!p0.hasControlFlow()) {
      EXPECT_LE(m1.program.code.size(), p0.code.size());  // (unrolling may grow the others)
    }
    PointEvaluator e0(p0), e1(m1.program), et(tape);
    IntervalEvaluator ie(m1.program);
    GradientEvaluator ge(m1.program);
    const size_t xd = static_cast<size_t>(std::clamp(p0.xDim, 1, 4));
    std::vector<double> params(std::max(1, p0.aDim), 0.0);
    for (const auto& pt : c.points) {
      std::vector<double> x(pt.begin(), pt.begin() + xd);
      PointResult r0 = e0.eval(x, params), r1 = e1.eval(x, params);
      ASSERT_EQ(r0.status, r1.status) << r0.error << " / " << r1.error;
      if (r0.status != EvalStatus::Ok) continue;
      EXPECT_TRUE(close(r0.value, r1.value, 1e-12)) << r0.value << " vs " << r1.value;
      PointResult rt = et.eval(x, params);
      if (rt.status == EvalStatus::Ok) {
        EXPECT_TRUE(close(rt.value, r1.value, 1e-12));
      }
      if (std::isnan(r1.value)) continue;  // e.g. mod(x, 0): NaN without an error
      // Interval containment over boxes around the point.
      for (double h : {1e-5, 1e-2, 0.3}) {
        std::vector<Interval> box(xd);
        for (size_t i = 0; i < xd; ++i) box[i] = {x[i] - h, x[i] + h};
        Interval r = ie.eval(box, params);
        for (int k = 0; k < 12; ++k) {
          std::vector<double> y(xd);
          for (size_t i = 0; i < xd; ++i)
            y[i] = k < 4 ? x[i] + ((k >> (i % 2)) & 1 ? h : -h) : x[i] + h * u(rng);
          for (size_t i = 0; i < xd; ++i) y[i] = std::clamp(y[i], box[i].lo, box[i].hi);
          if (k == 0) y = x;
          PointResult v = e1.eval(y, params);
          if (v.status != EvalStatus::Ok || std::isnan(v.value)) continue;
          ++intervalChecks;
          ASSERT_TRUE(r.contains(v.value))
              << "h=" << h << " value " << v.value << " not in [" << r.lo << ", " << r.hi << "]";
        }
      }
      // Gradient vs central differences where both one-sided differences agree. The origin
      // is skipped: R-functions of R-functions of coordinates are not differentiable there
      // and the one-sided differences need not show it (x|y&z along x is flat).
      GradientResult g = ge.eval(x, params);
      ASSERT_EQ(g.status, EvalStatus::Ok);
      EXPECT_EQ(g.value, r1.value);
      if (std::all_of(x.begin(), x.end(), [](double v) { return v == 0; })) continue;
      for (size_t i = 0; i < std::min<size_t>(3, xd); ++i) {
        const double h = 1e-6;
        std::vector<double> xp = x, xm = x;
        xp[i] += h;
        xm[i] -= h;
        PointResult fp = e1.eval(xp, params), fm = e1.eval(xm, params);
        if (fp.status != EvalStatus::Ok || fm.status != EvalStatus::Ok) continue;
        double fwd = (fp.value - r1.value) / h, bwd = (r1.value - fm.value) / h;
        if (std::fabs(fwd - bwd) > 1e-3 * (1 + std::fabs(fwd))) continue;
        double fd = (fp.value - fm.value) / (2 * h);
        if (std::fabs(fd) > 1e4) continue;  // a singular point (e.g. atan2 at the origin)
        ++gradientChecks;
        EXPECT_NEAR(g.grad[i], fd, 1e-4 * (1 + std::fabs(fd))) << "d/dx" << i + 1;
      }
    }
  }
}

TEST(ModelAgreement, ConformanceModels) {
  std::vector<ModelCase> cases = loadCases();
  if (cases.empty()) GTEST_SKIP() << "no conformance cases under " << FREP_SHARED_DIR;
  Counts n;
  checkModels(cases, n);
  EXPECT_GT(n.models, 10);
  EXPECT_GT(n.intervalChecks, 1000);
  EXPECT_GT(n.gradientChecks, 500);
  std::printf("%d models, %d interval checks, %d gradient checks\n", n.models, n.intervalChecks,
              n.gradientChecks);
}

// The project's own models (assets/models), at random points in two cubes.
TEST(ModelAgreement, AssetModels) {
  fs::path dir = fs::path(FREP_SOURCE_DIR) / "assets" / "models";
  ASSERT_TRUE(fs::is_directory(dir)) << dir << " is missing";
  std::vector<ModelCase> cases;
  std::mt19937 rng(7);
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".hf") continue;
    ModelCase c{e.path().stem().string(), e.path(), {}};
    for (double r : {1.5, 6.0}) {
      std::uniform_real_distribution<double> u(-r, r);
      for (int k = 0; k < 25; ++k) c.points.push_back({u(rng), u(rng), u(rng), 0});
    }
    cases.push_back(std::move(c));
  }
  Counts n;
  checkModels(cases, n);
  EXPECT_EQ(n.models, static_cast<int>(cases.size()));
  EXPECT_GT(n.intervalChecks, 100);
  std::printf("%d models, %d interval checks, %d gradient checks\n", n.models, n.intervalChecks,
              n.gradientChecks);
}

}  // namespace
}  // namespace hfc
