// libFuzzer, differential: the optimised program against the unoptimised one at a few
// points. The passes (constant folding, CSE, DCE) must not change a value or a status.
#include "hfc/eval/evaluators.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto opt = frep::fuzz::compileInput(data, size, true);
  if (!opt) return 0;
  auto plain = frep::fuzz::compileInput(data, size, false);
  if (!plain) __builtin_trap();  // optimising cannot make a model compile
  hfc::PointEvaluator eo(*opt), ep(*plain);
  std::vector<double> a = frep::fuzz::params(*opt);
  for (const auto& x : frep::fuzz::samplePoints()) {
    hfc::PointResult ro = eo.eval(x, a), rp = ep.eval(x, a);
    if (ro.status != rp.status) __builtin_trap();
    if (ro.status == hfc::EvalStatus::Ok && !frep::fuzz::sameValue(ro.value, rp.value))
      __builtin_trap();
  }
  return 0;
}
