// BatchEvaluator: owns the Program, compiles a tape per use (value, value+attributes,
// value+gradient) lazily and again after setParams (parameters are folded into the tapes as
// immediates), and runs the ISA variant chosen at start-up with FTZ/DAZ set for the call.
#include "hfc/batch/batch_evaluator.h"

#include <xmmintrin.h>

#include <cstdlib>
#include <optional>
#include <vector>

#include "hfc/batch/run_tape.h"
#include "hfc/batch/tape.h"

namespace hfc {

using namespace batch;

struct BatchEvaluator::Impl {
  Program prog;
  std::vector<double> params;
  std::optional<Tape> tapes[3];  // by LirMode
  RunFn run = selectRunner();
  bool capHit = false;
  float* regs = nullptr;
  int32_t* masks = nullptr;
  size_t regFloats = 0, maskInts = 0;
  std::vector<float*> attrOuts;  // evalWithAttrs' output table, kept to avoid allocating per call

  ~Impl() {
    std::free(regs);
    std::free(masks);
  }

  const Tape& tape(LirMode m) {
    auto& t = tapes[static_cast<int>(m)];
    if (!t) {
      t = buildTape(lowerToLir(prog, params, m));
      t->valueOutputs = m == LirMode::Grad ? 4 : 1;  // the value (and gradient), not s[]
    }
    return *t;
  }

  void reserve(const Tape& t, int chunk) {
    {
      size_t rf = static_cast<size_t>(t.regCount) * chunk;
      size_t mi = 2 * static_cast<size_t>(t.maxDepth + 1) * chunk;
      if (rf > regFloats) {
        std::free(regs);
        regs = static_cast<float*>(std::aligned_alloc(64, std::max<size_t>(rf, 1) * sizeof(float)));
        regFloats = rf;
      }
      if (mi > maskInts) {
        std::free(masks);
        masks = static_cast<int32_t*>(std::aligned_alloc(64, mi * sizeof(int32_t)));
        maskInts = mi;
      }
    }
  }

  void exec(LirMode m, const float* xs, const float* ys, const float* zs, float* const* outs,
            int n) {
    if (n <= 0) return;
    const Tape& t = tape(m);
    RunArgs a;
    a.chunk = chooseChunk(n, t);
    reserve(t, a.chunk);
    a.in[0] = xs;
    a.in[1] = ys;
    a.in[2] = zs;
    a.outs = outs;
    a.n = n;
    a.regs = regs;
    a.masks = masks;
    const unsigned csr = _mm_getcsr();
    _mm_setcsr(csr | 0x8040);  // FTZ | DAZ
    run(t, a);
    _mm_setcsr(csr);
    capHit |= a.capHit;
  }
};

BatchEvaluator::BatchEvaluator(const Program& p) : impl_(std::make_unique<Impl>()) {
  impl_->prog = p;
  impl_->params.assign(std::max(p.aDim, 0), 0.0);
}

BatchEvaluator::~BatchEvaluator() = default;

void BatchEvaluator::setParams(std::span<const float> params) {
  std::vector<double> v(params.begin(), params.end());
  if (v.size() < impl_->params.size()) v.resize(impl_->params.size(), 0.0);
  if (v == impl_->params) return;
  impl_->params = std::move(v);
  for (auto& t : impl_->tapes) t.reset();
}

void BatchEvaluator::eval(const float* xs, const float* ys, const float* zs, float* out, int n) {
  float* outs[1] = {out};
  impl_->exec(LirMode::Value, xs, ys, zs, outs, n);
}

void BatchEvaluator::evalWithAttrs(const float* xs, const float* ys, const float* zs, float* out,
                                   float* const* attrs, int n) {
  const int k = static_cast<int>(impl_->prog.attrSlots.size());
  std::vector<float*>& outs = impl_->attrOuts;
  outs.assign(1 + k, nullptr);
  outs[0] = out;
  for (int i = 0; i < k; ++i) outs[1 + i] = attrs ? attrs[i] : nullptr;
  impl_->exec(LirMode::Attrs, xs, ys, zs, outs.data(), n);
  for (int i = k; attrs && i < impl_->prog.sDim; ++i)
    if (attrs[i])
      for (int j = 0; j < n; ++j) attrs[i][j] = 0.f;
}

void BatchEvaluator::evalGrad(const float* xs, const float* ys, const float* zs, float* out,
                              float* gx, float* gy, float* gz, int n) {
  float* outs[4] = {out, gx, gy, gz};
  impl_->exec(LirMode::Grad, xs, ys, zs, outs, n);
}

bool BatchEvaluator::loopCapHit() const { return impl_->capHit; }
int BatchEvaluator::valueInstructions() { return impl_->tape(LirMode::Value).opCount; }
int BatchEvaluator::gradientInstructions() { return impl_->tape(LirMode::Grad).opCount; }
void BatchEvaluator::resetLoopCap() { impl_->capHit = false; }

}  // namespace hfc
