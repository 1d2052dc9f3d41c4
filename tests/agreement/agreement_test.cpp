// Agreement of the four evaluators on every conformance model the reference evaluated
// (${FREP_SHARED_DIR}/conformance/cases) and on assets/models, at many random points and at
// the cases' own points:
//   * batch (float) = point (double) within 1e-4 relative, widened where float rounding of
//     large intermediate terms cancels into a small result, or where the point value itself
//     moves by as much when the inputs move by float rounding (branch edges);
//   * the interval result over small boxes around a point contains the point value;
//   * GradientEvaluator and batch evalGrad match central differences where f is smooth there.
// Points where point mode reports a domain error or the loop cap are skipped.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "hfc/batch/batch_evaluator.h"
#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"

namespace hfc::test {
namespace {

namespace fs = std::filesystem;

std::string casesDir() { return std::string(FREP_SHARED_DIR) + "/conformance/cases"; }

// Whether the reference evaluated the case somewhere: its .expect is no parse error and has a
// sample line with status 1 (cases that fail everywhere have nothing for the evaluators to
// agree on; tests/conformance checks them).
bool evaluatedByTheReference(const fs::path& expect) {
  std::ifstream f(expect);
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("parse-error", 0) == 0) return false;
    const size_t tab = line.find('\t');
    if (line.empty() || line[0] == '#' || tab == std::string::npos) continue;
    std::istringstream is(line.substr(tab + 1));
    std::string value;
    int status = 0;
    if (is >> value >> status && status == 1) return true;
  }
  return false;
}

// Conformance case names (those the reference evaluated), then the project's own models as
// "models/NAME".
std::vector<std::string> caseNames() {
  std::vector<std::string> names;
  std::error_code ec;
  if (fs::is_directory(casesDir(), ec))
    for (const auto& e : fs::directory_iterator(casesDir(), ec))
      if (e.path().extension() == ".hf" &&
          evaluatedByTheReference(fs::path(e.path()).replace_extension(".expect")))
        names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  std::vector<std::string> models;
  const std::string dir = std::string(FREP_SOURCE_DIR) + "/assets/models";
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".hf") models.push_back("models/" + e.path().stem().string());
  std::sort(models.begin(), models.end());
  names.insert(names.end(), models.begin(), models.end());
  return names;
}

std::string modelPath(const std::string& name) {
  if (name.rfind("models/", 0) == 0)
    return std::string(FREP_SOURCE_DIR) + "/assets/" + name + ".hf";
  return casesDir() + "/" + name + ".hf";
}

// The case's own sample points (first three coordinates), if its .expect lists values.
std::vector<std::array<double, 3>> casePoints(const std::string& name) {
  std::vector<std::array<double, 3>> pts;
  std::ifstream f(casesDir() + "/" + name + ".expect");
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("parse-error", 0) == 0) continue;
    std::istringstream is(line);
    std::array<double, 3> p{};
    if (is >> p[0] >> p[1] >> p[2]) pts.push_back(p);
  }
  return pts;
}

struct Sample {
  double x[3];
  double value;
  double magnitude = 0;  // largest |intermediate| (magnitudeProgram)
  std::vector<double> attrs;
};

// The program with its result replaced by the largest |value| among its top-level arithmetic
// values: the scale of the terms whose float rounding can cancel into the result.
Program magnitudeProgram(const Program& p) {
  Program m = p;
  Builder b(m);
  ValueId acc = b.constant(0);
  int depth = 0;
  for (size_t i = 0; i < p.code.size(); ++i) {
    const Instr& in = p.code[i];
    if (in.op == Op::If || in.op == Op::Loop) ++depth;
    if (in.op == Op::EndIf || in.op == Op::EndLoop) --depth;
    if (depth > 0 || !hasResult(in.op)) continue;
    if (in.op >= Op::Lt && in.op <= Op::Not) continue;  // 0/1 conditions
    acc = b.binary(Op::Max, acc, b.unary(Op::Abs, static_cast<ValueId>(i)));
  }
  m.result = acc;
  return m;
}

class Agreement : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (GetParam().empty()) GTEST_SKIP() << "no conformance cases at " << casesDir();
    const std::string path = modelPath(GetParam());
    model_ = compileFile(path);
    ASSERT_TRUE(model_.ok) << path << " does not compile";
    // The case's points and random ones in boxes of several sizes around the origin.
    std::vector<std::array<double, 3>> pts = casePoints(GetParam());
    std::mt19937 rng(42);
    for (double r : {1.0, 3.0, 10.0}) {
      std::uniform_real_distribution<float> u(static_cast<float>(-r), static_cast<float>(r));
      for (int i = 0; i < 100; ++i) pts.push_back({u(rng), u(rng), u(rng)});
    }
    // Float coordinates, so batch and point see the same point.
    PointEvaluator pe(model_.program);
    PointEvaluator pm(magnitudeProgram(model_.program));
    for (auto& p : pts) {
      Sample s;
      for (int k = 0; k < 3; ++k) s.x[k] = static_cast<float>(p[k]);
      PointResult r = pe.eval(s.x, params());
      if (r.status != EvalStatus::Ok || !std::isfinite(r.value)) continue;
      s.value = r.value;
      s.attrs = r.attrs;
      PointResult rm = pm.eval(s.x, params());
      s.magnitude = rm.status == EvalStatus::Ok ? rm.value : 0.0;
      samples_.push_back(s);
    }
  }
  std::vector<double> params() const {
    return std::vector<double>(std::max(model_.program.aDim, 1), 0.0);
  }

  // Largest change of the point value when each coordinate moves by float rounding; +inf
  // when a neighbour has no value.
  double sensitivity(const PointEvaluator& pe, const Sample& s) const {
    double worst = 0;
    for (int k = 0; k < 3; ++k)
      for (double sgn : {-1.0, 1.0}) {
        double y[3] = {s.x[0], s.x[1], s.x[2]};
        y[k] += sgn * 4 * std::max(std::fabs(y[k]), 1e-3) * 6e-8;
        PointResult r = pe.eval(y, params());
        if (r.status != EvalStatus::Ok) return INFINITY;
        worst = std::max(worst, std::fabs(r.value - s.value));
      }
    return worst;
  }

  CompiledModel model_;
  std::vector<Sample> samples_;
};

TEST_P(Agreement, BatchEqualsPoint) {
  const int n = static_cast<int>(samples_.size());
  ASSERT_GT(n, 0) << GetParam() << ": no point with a value";
  std::vector<float> xs(n), ys(n), zs(n), out(n);
  for (int i = 0; i < n; ++i) {
    xs[i] = static_cast<float>(samples_[i].x[0]);
    ys[i] = static_cast<float>(samples_[i].x[1]);
    zs[i] = static_cast<float>(samples_[i].x[2]);
  }
  BatchEvaluator be(model_.program);
  be.eval(xs.data(), ys.data(), zs.data(), out.data(), n);
  PointEvaluator pe(model_.program);
  int bad = 0;
  for (int i = 0; i < n; ++i) {
    const Sample& s = samples_[i];
    // Relative 1e-4, widened by cancellation: a few float ulps of the largest intermediate, and
    // 50x the change of the double value under float-sized moves of the point.
    double err = std::fabs(out[i] - s.value);
    double tol = 1e-4 * std::max(1.0, std::fabs(s.value)) + 4e-7 * s.magnitude;
    if (err <= tol) continue;
    if (err <= tol + 50 * sensitivity(pe, s)) continue;
    if (bad++ < 5)
      ADD_FAILURE() << GetParam() << " at (" << s.x[0] << ", " << s.x[1] << ", " << s.x[2]
                    << "): batch " << out[i] << ", point " << s.value;
  }
  EXPECT_EQ(bad, 0) << GetParam() << ": " << bad << " of " << n << " points disagree";

  // Attributes s[1..K] (evalWithAttrs) against the point evaluator's, same tolerance rule;
  // and the value of the attribute tape equals the value-only tape's.
  const int K = static_cast<int>(model_.program.attrSlots.size());
  if (K == 0) return;
  std::vector<std::vector<float>> attr(K, std::vector<float>(n));
  std::vector<float*> ptrs;
  for (auto& a : attr) ptrs.push_back(a.data());
  std::vector<float> out2(n);
  be.evalWithAttrs(xs.data(), ys.data(), zs.data(), out2.data(), ptrs.data(), n);
  EXPECT_EQ(out, out2);
  int badA = 0;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < K && k < static_cast<int>(samples_[i].attrs.size()); ++k) {
      double want = samples_[i].attrs[k], err = std::fabs(attr[k][i] - want);
      if (err <= 1e-4 * std::max(1.0, std::fabs(want))) continue;
      if (std::isnan(want) && std::isnan(attr[k][i])) continue;
      if (badA++ < 5)
        ADD_FAILURE() << GetParam() << " s[" << k + 1 << "] at (" << samples_[i].x[0] << ", "
                      << samples_[i].x[1] << ", " << samples_[i].x[2] << "): batch " << attr[k][i]
                      << ", point " << want;
    }
  EXPECT_EQ(badA, 0);
}

TEST_P(Agreement, IntervalContainsPointValue) {
  IntervalEvaluator ie(model_.program);
  int bad = 0;
  for (const Sample& s : samples_)
    for (double r : {1e-4, 1e-2, 0.3}) {
      Interval box[3];
      for (int k = 0; k < 3; ++k) box[k] = {s.x[k] - r, s.x[k] + r};
      Interval iv = ie.eval(box, params());
      if (iv.contains(s.value)) continue;
      if (bad++ < 5)
        ADD_FAILURE() << GetParam() << " box radius " << r << " at (" << s.x[0] << ", " << s.x[1]
                      << ", " << s.x[2] << "): [" << iv.lo << ", " << iv.hi << "] misses "
                      << s.value;
    }
  EXPECT_EQ(bad, 0);
}

TEST_P(Agreement, GradientsMatchCentralDifferences) {
  PointEvaluator pe(model_.program);
  GradientEvaluator ge(model_.program);
  BatchEvaluator be(model_.program);
  int smooth = 0, bad = 0;
  for (const Sample& s : samples_) {
    // Smooth here when central differences with two step sizes agree and so do the one-sided
    // ones (symmetric kinks such as |x| at 0 fool central differences alone).
    double g1[3], g2[3];
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k) {
      double f0 = s.value, fwd = 0, bwd = 0;
      for (int pass = 0; pass < 2 && ok; ++pass) {
        double h = (pass ? 1e-4 : 1e-5) * std::max(1.0, std::fabs(s.x[k]));
        double a[3] = {s.x[0], s.x[1], s.x[2]}, b[3] = {s.x[0], s.x[1], s.x[2]};
        a[k] += h;
        b[k] -= h;
        PointResult ra = pe.eval(a, params()), rb = pe.eval(b, params());
        ok = ra.status == EvalStatus::Ok && rb.status == EvalStatus::Ok;
        (pass ? g2 : g1)[k] = (ra.value - rb.value) / (2 * h);
        if (pass == 0) {
          fwd = (ra.value - f0) / h;
          bwd = (f0 - rb.value) / h;
        }
      }
      if (ok)
        ok = std::fabs(g1[k] - g2[k]) <= 1e-4 * (1 + std::fabs(g1[k])) &&
             std::fabs(fwd - bwd) <= 1e-3 * (1 + std::fabs(g1[k]));
    }
    if (!ok) continue;
    ++smooth;
    GradientResult gr = ge.eval(s.x, params());
    float x = static_cast<float>(s.x[0]), y = static_cast<float>(s.x[1]),
          z = static_cast<float>(s.x[2]);
    float v, gx, gy, gz;
    be.evalGrad(&x, &y, &z, &v, &gx, &gy, &gz, 1);
    const float bg[3] = {gx, gy, gz};
    double scale = 1 + std::fabs(g1[0]) + std::fabs(g1[1]) + std::fabs(g1[2]);
    for (int k = 0; k < 3; ++k) {
      bool gOk = gr.status == EvalStatus::Ok && std::fabs(gr.grad[k] - g1[k]) <= 1e-4 * scale;
      bool bOk = std::fabs(bg[k] - g1[k]) <= 1e-2 * scale;
      if ((!gOk || !bOk) && bad++ < 5)
        ADD_FAILURE() << GetParam() << " d/dx" << k + 1 << " at (" << s.x[0] << ", " << s.x[1]
                      << ", " << s.x[2] << "): central " << g1[k] << ", GradientEvaluator "
                      << gr.grad[k] << ", batch " << bg[k];
    }
  }
  EXPECT_EQ(bad, 0) << GetParam() << ": " << smooth << " smooth points";
}

// The cases, and without ../shared one placeholder that skips with a message.
std::vector<std::string> paramNames() {
  std::vector<std::string> n = caseNames();
  if (!fs::is_directory(casesDir())) n.push_back("");
  return n;
}

INSTANTIATE_TEST_SUITE_P(Conformance, Agreement, ::testing::ValuesIn(paramNames()),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                           std::string s = i.param.empty() ? "no_cases" : i.param;
                           for (char& c : s)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

}  // namespace
}  // namespace hfc::test
