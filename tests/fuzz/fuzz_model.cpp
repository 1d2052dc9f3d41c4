// libFuzzer: the front end end to end (lex, parse, lower, optimise) and the strict point
// evaluator at a few points. Any input must come back as diagnostics or as a verified
// program that evaluates to a value or a status, never a crash or a hang.
#include "hfc/eval/evaluators.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto p = frep::fuzz::compileInput(data, size, true);
  if (!p) return 0;
  hfc::PointEvaluator ev(*p);
  std::vector<double> a = frep::fuzz::params(*p);
  for (const auto& x : frep::fuzz::samplePoints()) (void)ev.eval(x, a);
  return 0;
}
