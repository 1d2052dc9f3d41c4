// Method selection for --method (see method_choice.h for the rule).
#include "hfc/methods/method_choice.h"

#include "hfc/methods/analytic.h"

namespace hfc {

MethodChoice chooseMethod(const Program& p, std::span<const double> params, RayMethod requested) {
  MethodChoice c;
  switch (requested) {
    case RayMethod::Approx:
      c.method = RayMethod::Approx;
      c.reason = "requested";
      return c;
    case RayMethod::Interval:
      c.method = RayMethod::Interval;
      c.reason = "requested";
      return c;
    case RayMethod::Analytic: {
      AnalyticRecognition r = recogniseAnalytic(p, params);
      c.method = RayMethod::Analytic;
      if (r.model) {
        c.reason = "requested; " + std::to_string(r.model->leaves.size()) +
                   " polynomial leaves of degree <= " + std::to_string(r.model->maxDegree);
      } else {
        c.ok = false;
        c.reason = "the model is not a CSG tree of polynomials of degree <= 4: " + r.reason;
      }
      return c;
    }
    case RayMethod::Auto: {
      AnalyticRecognition r = recogniseAnalytic(p, params);
      if (r.model) {
        c.method = RayMethod::Analytic;
        c.reason = "auto: CSG tree of " + std::to_string(r.model->leaves.size()) +
                   " polynomial leaves of degree <= " + std::to_string(r.model->maxDegree) +
                   " (exact roots)";
      } else {
        c.method = RayMethod::Approx;
        c.reason = "auto: not analytic (" + r.reason +
                   "); approximate sign search + Newton is the fastest general method";
      }
      return c;
    }
  }
  return c;
}

}  // namespace hfc
