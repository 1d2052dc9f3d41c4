// Method resolution for the CPU renderer (see method_select.h).
#include "cpu/method_select.h"

#include <algorithm>

#include "frep/scene/renderer.h"
#include "hfc/methods/method_choice.h"

namespace frep::cpu {

namespace {
hfc::RayMethod toHfc(Method m) {
  switch (m) {
    case Method::Approx: return hfc::RayMethod::Approx;
    case Method::Analytic: return hfc::RayMethod::Analytic;
    case Method::Interval: return hfc::RayMethod::Interval;
    case Method::Auto: break;
  }
  return hfc::RayMethod::Auto;
}
}  // namespace

ResolvedMethod resolveMethod(const hfc::Program& program, Method requested,
                             const std::vector<double>& params, bool reference) {
  std::vector<double> a(std::max(program.aDim, 1), 0.0);
  for (size_t i = 0; i < a.size() && i < params.size(); ++i) a[i] = params[i];
  hfc::MethodChoice c = hfc::chooseMethod(program, a, toHfc(requested));
  if (!c.ok) throw RenderError("--method analytic: " + c.reason);
  ResolvedMethod r;
  r.reason = c.reason;
  switch (c.method) {
    case hfc::RayMethod::Analytic: {
      hfc::AnalyticRecognition rec = hfc::recogniseAnalytic(program, a);
      if (!rec.model) throw RenderError("--method analytic: " + rec.reason);
      r.method = SearchMethod::Analytic;
      r.name = "analytic";
      r.model = std::move(rec.model);
      if (reference) r.reason += "; reference mode: analytic roots in double";
      return r;
    }
    case hfc::RayMethod::Interval:
      if (reference) {
        r.name = "approx";
        r.reason = "reference mode: the yardstick for interval is approx in double, step/8, "
                   "tolerance 1e-7";
        return r;
      }
      r.method = SearchMethod::Interval;
      r.name = "interval";
      return r;
    default:
      r.name = "approx";
      if (reference) r.reason += "; reference mode: double, step/8, tolerance 1e-7";
      return r;
  }
}

}  // namespace frep::cpu
