// libFuzzer, differential: interval containment. For boxes around the sample points, every
// value the point evaluator gives (status Ok) at the box's corners and centre lies inside
// the interval evaluator's enclosure of that box.
#include "hfc/eval/evaluators.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto p = frep::fuzz::compileInput(data, size, true);
  if (!p) return 0;
  hfc::PointEvaluator pe(*p);
  hfc::IntervalEvaluator ie(*p);
  std::vector<double> a = frep::fuzz::params(*p);
  for (const auto& c : frep::fuzz::samplePoints())
    for (double r : {0.0, 0.01, 0.5}) {
      std::vector<hfc::Interval> box;
      for (double v : c) box.push_back({v - r, v + r});
      hfc::Interval f = ie.eval(box, a);
      for (int corner = 0; corner <= 8; ++corner) {
        std::vector<double> x(c);
        for (int k = 0; k < 3 && corner < 8; ++k) x[k] += (corner >> k & 1) ? r : -r;
        hfc::PointResult v = pe.eval(x, a);
        if (v.status == hfc::EvalStatus::Ok && !std::isnan(v.value) && !f.contains(v.value))
          __builtin_trap();
      }
    }
  return 0;
}
