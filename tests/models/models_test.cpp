// Every model in assets/models compiles without errors and has a sensible share of inside
// points (f >= 0) in the bounding box its header comment states.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"

namespace {

struct Case {
  const char* file;
  double lo[3], hi[3];
  double minShare, maxShare;  // of inside points
  double t;                   // a[1]
};

const Case kCases[] = {
    {"cup.hf", {-6, -3, -6}, {6, 0.5, 6}, 0.002, 0.5, 0},
    {"shikki.hf", {-21, -5, -13}, {21, 19, 13}, 0.01, 0.5, 0},
    {"noise_csg.hf", {-8, -8, -8}, {8, 8, 8}, 0.1, 0.7, 0},
    {"metamorphosis.hf", {-7, -3, -7}, {7, 7, 7}, 0.004, 0.6, 0.5},
    {"metamorphosis.hf", {-7, -3, -7}, {7, 7, 7}, 0.005, 0.6, 0.0},
    {"metamorphosis.hf", {-7, -3, -7}, {7, 7, 7}, 0.005, 0.6, 1.0},
    {"fractal.hf", {-5.5, -5.5, -5.5}, {5.5, 5.5, 5.5}, 0.2, 0.7, 0},
    {"sphere.hf", {-10, -10, -10}, {10, 10, 10}, 0.02, 0.1, 0},
    {"torus.hf", {-10, -10, -10}, {10, 10, 10}, 0.01, 0.1, 0},
    {"ellipsoid.hf", {-10, -10, -10}, {10, 10, 10}, 0.02, 0.2, 0},
};

TEST(Models, CompileAndHaveInsidePoints) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.file);
    hfc::CompiledModel m = hfc::compileFile(std::string(FREP_MODELS_DIR) + "/" + c.file);
    ASSERT_TRUE(m.ok) << (m.diagnostics.empty() ? "" : hfc::formatDiagnostic(m.diagnostics[0]));
    for (const hfc::Diagnostic& d : m.diagnostics)
      EXPECT_NE(d.severity, hfc::Diagnostic::Severity::Error);
    hfc::PointEvaluator ev(m.program);
    std::mt19937_64 g(7);
    std::vector<double> a(std::max(1, m.program.aDim), 0.0);
    a[0] = c.t;
    int inside = 0, n = 3000;
    for (int i = 0; i < n; ++i) {
      std::vector<double> p(3);
      for (int k = 0; k < 3; ++k)
        p[k] = std::uniform_real_distribution<double>(c.lo[k], c.hi[k])(g);
      hfc::PointResult r = ev.eval(p, a);
      ASSERT_EQ(r.status, hfc::EvalStatus::Ok) << r.error;
      ASSERT_TRUE(std::isfinite(r.value));
      if (r.value >= 0) ++inside;
    }
    double share = static_cast<double>(inside) / n;
    EXPECT_GE(share, c.minShare);
    EXPECT_LE(share, c.maxShare);
  }
}

// The boundary of each model is inside its stated box: f < 0 on the faces of the box.
TEST(Models, OutsideOnTheBoxFaces) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.file);
    hfc::CompiledModel m = hfc::compileFile(std::string(FREP_MODELS_DIR) + "/" + c.file);
    ASSERT_TRUE(m.ok);
    hfc::PointEvaluator ev(m.program);
    std::mt19937_64 g(11);
    std::vector<double> a(std::max(1, m.program.aDim), 0.0);
    a[0] = c.t;
    for (int i = 0; i < 600; ++i) {
      std::vector<double> p(3);
      for (int k = 0; k < 3; ++k)
        p[k] = std::uniform_real_distribution<double>(c.lo[k], c.hi[k])(g);
      int face = i % 6;
      p[face / 2] = face % 2 ? c.hi[face / 2] : c.lo[face / 2];
      hfc::PointResult r = ev.eval(p, a);
      ASSERT_EQ(r.status, hfc::EvalStatus::Ok) << r.error;
      EXPECT_LT(r.value, 0) << p[0] << "," << p[1] << "," << p[2];
    }
  }
}

}  // namespace

namespace {

// The other CPU evaluators agree with the point evaluator on every model: the interval
// over a small box contains the point value, the gradient matches central differences.
TEST(Models, IntervalAndGradientAgree) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.file);
    hfc::CompiledModel m = hfc::compileFile(std::string(FREP_MODELS_DIR) + "/" + c.file);
    ASSERT_TRUE(m.ok);
    hfc::PointEvaluator pe(m.program);
    hfc::IntervalEvaluator ie(m.program);
    hfc::GradientEvaluator ge(m.program);
    std::mt19937_64 g(5);
    std::vector<double> a(std::max(1, m.program.aDim), 0.0);
    a[0] = c.t;
    for (int i = 0; i < 100; ++i) {
      std::vector<double> p(3);
      for (int k = 0; k < 3; ++k)
        p[k] = std::uniform_real_distribution<double>(c.lo[k], c.hi[k])(g);
      hfc::PointResult r = pe.eval(p, a);
      ASSERT_EQ(r.status, hfc::EvalStatus::Ok);
      std::vector<hfc::Interval> box(3);
      for (int k = 0; k < 3; ++k) box[k] = {p[k] - 1e-3, p[k] + 1e-3};
      hfc::Interval iv = ie.eval(box, a);
      double slack = 1e-9 * std::max(1.0, std::fabs(r.value));
      EXPECT_LE(iv.lo, r.value + slack);
      EXPECT_GE(iv.hi, r.value - slack);
      hfc::GradientResult gr = ge.eval(p, a);
      ASSERT_EQ(gr.status, hfc::EvalStatus::Ok);
      EXPECT_NEAR(gr.value, r.value, slack);
      for (int k = 0; k < 3; ++k) {
        double h = 1e-5;
        std::vector<double> q1 = p, q2 = p;
        q1[k] += h;
        q2[k] -= h;
        double f1 = pe.eval(q1, a).value, f2 = pe.eval(q2, a).value;
        double fd = (f1 - f2) / (2 * h);
        // piecewise models (fractal folds, Selects) may have a kink within h: skip those
        double f0 = r.value, curv = std::fabs(f1 - 2 * f0 + f2);
        if (curv > 1e-4 * std::max(1.0, std::fabs(f0))) continue;
        EXPECT_NEAR(gr.grad[k], fd, 1e-4 * std::max(1.0, std::fabs(fd)));
      }
    }
  }
}

}  // namespace
