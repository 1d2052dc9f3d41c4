// Choosing the ray-surface method for a model: `auto` takes the analytic method when the
// model is a CSG tree of degree <= 4 polynomials, otherwise the approximate method (the
// measured speed/accuracy trade-off, bench/methods: interval analysis is slower on every
// benchmark model and is kept for thin features a coarse step could miss). An explicit
// `analytic` request on a model that does not qualify is refused with the first
// non-polynomial part.
#pragma once

#include <span>
#include <string>

#include "hfc/ir/ir.h"
#include "hfc/methods/ray_method.h"

namespace hfc {

struct MethodChoice {
  RayMethod method = RayMethod::Approx;  // never Auto
  bool ok = true;                        // false: the request cannot be honoured (see reason)
  std::string reason;                    // why this method (or why refused)
};

MethodChoice chooseMethod(const Program& p, std::span<const double> params, RayMethod requested);

}  // namespace hfc
