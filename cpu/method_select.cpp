// Method resolution for the CPU renderer (see method_select.h).
#include "cpu/method_select.h"

#include <algorithm>

#include "hfc/methods/method_choice.h"
#include "render/renderer.h"

namespace frep::cpu {

ResolvedMethod resolveMethod(const hfc::Program& program, Method requested,
                             const std::vector<double>& params, bool reference) {
  std::vector<double> a(std::max(program.aDim, 1), 0.0);
  for (size_t i = 0; i < a.size() && i < params.size(); ++i) a[i] = params[i];
  hfc::MethodChoice c = hfc::chooseMethod(program, a, requested);
  if (!c.ok) throw RenderError("--method analytic: " + c.reason);
  ResolvedMethod r;
  r.reason = c.reason;
  switch (c.method) {
    case Method::Analytic: {
      hfc::AnalyticRecognition rec = hfc::recogniseAnalytic(program, a);
      if (!rec.model) throw RenderError("--method analytic: " + rec.reason);
      r.method = Method::Analytic;
      r.model = std::move(rec.model);
      if (reference) r.reason += "; reference mode: analytic roots in double";
      return r;
    }
    case Method::Interval:
      if (reference) {
        r.reason =
            "reference mode: the yardstick for interval is approx in double, step/8, "
            "tolerance 1e-7";
        return r;
      }
      r.method = Method::Interval;
      return r;
    case Method::Approx:
    case Method::Auto:  // chooseMethod never answers Auto
      if (reference) r.reason += "; reference mode: double, step/8, tolerance 1e-7";
      return r;
  }
  return r;
}

}  // namespace frep::cpu
