// evalGrad: forward-mode gradients in float against central differences of the double point
// evaluator, on smooth programs that use most differentiable ops, slots and branches; and its
// value, which is eval's bit for bit (the CPU refinement takes a bracket end's value from it).
#include <bit>
#include <filesystem>

#include "hfc/compile.h"
#include "tests/batch/batch_test_util.h"

namespace hfc::test {
namespace {

// Central differences in double at x (h = 1e-5); false when a neighbour has a domain error.
bool centralGrad(const PointEvaluator& pe, const double x[3], double g[3]) {
  const double h = 1e-5;
  for (int k = 0; k < 3; ++k) {
    double a[3] = {x[0], x[1], x[2]}, b[3] = {x[0], x[1], x[2]};
    a[k] += h;
    b[k] -= h;
    PointResult ra = pe.eval(a, {}), rb = pe.eval(b, {});
    if (ra.status != EvalStatus::Ok || rb.status != EvalStatus::Ok) return false;
    g[k] = (ra.value - rb.value) / (2 * h);
  }
  return true;
}

void expectGradMatches(const Program& p, const Points& pts, const std::string& what,
                       int minCompared) {
  BatchEvaluator be(p);
  PointEvaluator pe(p);
  const int n = pts.n();
  std::vector<float> v(n), gx(n), gy(n), gz(n), v2(n);
  be.evalGrad(pts.x.data(), pts.y.data(), pts.z.data(), v.data(), gx.data(), gy.data(), gz.data(),
              n);
  be.eval(pts.x.data(), pts.y.data(), pts.z.data(), v2.data(), n);
  int compared = 0, bad = 0;
  for (int i = 0; i < n; ++i) {
    double x[3] = {pts.x[i], pts.y[i], pts.z[i]}, g[3];
    if (!centralGrad(pe, x, g)) continue;
    ++compared;
    EXPECT_EQ(std::bit_cast<uint32_t>(v[i]), std::bit_cast<uint32_t>(v2[i]))
        << what << ": value of evalGrad " << v[i] << " vs eval " << v2[i];
    const float got[3] = {gx[i], gy[i], gz[i]};
    double scale = 1 + std::fabs(g[0]) + std::fabs(g[1]) + std::fabs(g[2]);
    for (int k = 0; k < 3; ++k)
      if (std::fabs(got[k] - g[k]) > 2e-3 * scale && bad++ < 5)
        ADD_FAILURE() << what << " d/dx" << k + 1 << " at (" << x[0] << ", " << x[1] << ", " << x[2]
                      << "): batch " << got[k] << ", central " << g[k];
  }
  EXPECT_GE(compared, minCompared) << what;
}

// Smooth points: away from kinks of min/max/abs (ties in the random set are avoided).
Points smoothPoints(int n) {
  Points p = randomPoints(n, 1.7f, 11);
  for (int i = 0; i < n; ++i) {
    p.y[i] = p.y[i] * 0.9f + 0.05f;
    p.x[i] += 0.013f;  // off the half-integers of randomPoints (kinks of fmod and frac)
    if (std::fabs(p.x[i] - p.y[i]) < 1e-2f) p.x[i] += 0.05f;
    if (std::fabs(p.x[i]) < 1e-2f) p.x[i] = 0.3f;
  }
  return p;
}

TEST(BatchGrad, ArithmeticAndTranscendentalOps) {
  Program p;
  Builder b(p);
  ValueId x = b.input(0), y = b.input(1), z = b.input(2);
  auto U = [&](Op op, ValueId a) { return b.unary(op, a); };
  auto B = [&](Op op, ValueId a, ValueId c) { return b.binary(op, a, c); };
  ValueId r2 = b.add(b.add(b.sq(x), b.mul(y, y)), b.sq(z));
  ValueId t1 = b.mul(U(Op::Sin, x), U(Op::Exp, b.mul(y, b.constant(0.3))));
  ValueId t2 = U(Op::Sqrt, b.add(r2, b.constant(1)));
  ValueId t3 = B(Op::ROr, b.sub(x, y), z);
  ValueId t4 = B(Op::RAnd, B(Op::RSub, x, z), b.add(y, b.constant(0.3)));
  ValueId t5 = B(Op::Atan2, y, b.add(x, b.constant(4)));
  ValueId t6 = b.div(U(Op::Cos, z), b.add(r2, b.constant(2)));
  ValueId t7 = U(Op::Log, b.add(r2, b.constant(0.5)));
  ValueId t8 = b.add(U(Op::Tanh, x), b.mul(U(Op::Sinh, b.mul(y, b.constant(0.5))), U(Op::Cosh, z)));
  ValueId t9 = b.add(U(Op::Atan, b.mul(x, z)), U(Op::Asin, b.mul(y, b.constant(0.5))));
  ValueId t10 =
      b.add(U(Op::Acos, b.mul(z, b.constant(0.5))), U(Op::Log10, b.add(b.sq(y), b.constant(1))));
  ValueId t11 =
      b.add(B(Op::Pow, x, b.constant(3)), B(Op::Pow, b.add(r2, b.constant(1)), b.constant(0.75)));
  ValueId t12 = b.add(B(Op::Pow, b.add(b.sq(y), b.constant(2)), b.mul(x, b.constant(0.5))),
                      U(Op::Tan, b.mul(z, b.constant(0.4))));
  ValueId t13 = b.add(b.add(B(Op::Max, x, y), B(Op::Min, y, b.neg(x))), U(Op::Abs, x));
  ValueId t14 = b.add(U(Op::Frac, b.mul(x, b.constant(0.1))),
                      B(Op::Fmod, b.add(x, b.constant(7)), b.constant(2.5)));
  ValueId sel = b.select(B(Op::Gt, z, b.constant(0)), b.mul(x, z), b.sq(y));
  ValueId all = t1;
  for (ValueId t : {t2, t3, t4, t5, t6, t7, t8, t9, t10, t11, t12, t13, t14, sel})
    all = b.add(all, t);
  p.result = b.zeroSetHint(all, b.sq(all));
  expectGradMatches(p, smoothPoints(600), "many ops", 400);
}

TEST(BatchGrad, ThroughSlotsBranchesAndLoops) {
  Program p;
  Builder b(p);
  int v = b.newSlot("v"), i = b.newSlot("i");
  b.store(v, b.mul(b.input(0), b.input(1)));
  b.beginIf(b.binary(Op::Gt, b.input(2), b.constant(0)));
  b.store(v, b.add(b.load(v), b.sq(b.input(2))));
  b.beginElse();
  b.store(v, b.sub(b.load(v), b.unary(Op::Sin, b.input(2))));
  b.endIf();
  b.store(i, b.constant(0));
  b.beginLoop(0);
  b.loopTest(b.binary(Op::Lt, b.load(i), b.constant(3)));
  b.store(v, b.add(b.mul(b.load(v), b.constant(0.5)), b.input(0)));
  b.store(i, b.add(b.load(i), b.constant(1)));
  b.endLoop();
  int arr = b.newArray("arr", 2);
  b.store(arr, b.input(1));
  b.store(arr + 1, b.input(2));
  ValueId idx = b.add(b.binary(Op::Gt, b.input(0), b.constant(0)), b.constant(1));
  p.result = b.add(b.load(v), b.mul(b.loadIndexed(arr, 2, idx), b.input(0)));
  expectGradMatches(p, smoothPoints(500), "slots, branches, loops", 400);
}

TEST(BatchGrad, ValueIsEvalsBitForBitOnTheAssetModels) {
  int models = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(FREP_ASSETS_DIR "/models")) {
    if (e.path().extension() != ".hf") continue;
    CompiledModel m = compileFile(e.path().string());
    ASSERT_TRUE(m.ok) << e.path();
    BatchEvaluator be(m.program);
    for (float scale : {1.5f, 12.f}) {
      const Points pts = randomPoints(700, scale, 5);
      const int n = pts.n();
      std::vector<float> v(n), gx(n), gy(n), gz(n), v2(n);
      be.evalGrad(pts.x.data(), pts.y.data(), pts.z.data(), v.data(), gx.data(), gy.data(),
                  gz.data(), n);
      be.eval(pts.x.data(), pts.y.data(), pts.z.data(), v2.data(), n);
      int bad = 0;
      for (int i = 0; i < n; ++i)
        if (std::bit_cast<uint32_t>(v[i]) != std::bit_cast<uint32_t>(v2[i]) && bad++ < 3)
          ADD_FAILURE() << e.path().filename() << " at (" << pts.x[i] << ", " << pts.y[i] << ", "
                        << pts.z[i] << "): evalGrad " << v[i] << ", eval " << v2[i];
    }
    ++models;
  }
  EXPECT_GE(models, 20);
}

}  // namespace
}  // namespace hfc::test
