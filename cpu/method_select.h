// Which ray-surface method a CPU render uses (approx, analytic or interval): the scene's
// request resolved through hfc::chooseMethod (auto: analytic when the model is a CSG tree of
// polynomials, otherwise approx), with the analytic model it needs. Reference mode keeps the
// double fine-step approximate method as the yardstick, except for the analytic method
// (double analytic).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cpu/ray_search.h"
#include "hfc/ir/ir.h"
#include "hfc/methods/analytic.h"
#include "render/scene.h"

namespace frep::cpu {

struct ResolvedMethod {
  Method method = Method::Approx;           // never Auto
  std::string reason;                       // for RenderInfo::methodReason
  std::optional<hfc::AnalyticModel> model;  // Method::Analytic only
};

// Throws frep::RenderError (with hfc's reason, naming the first non-polynomial part) when the
// analytic method is requested for a model that does not qualify.
ResolvedMethod resolveMethod(const hfc::Program& program, Method requested,
                             const std::vector<double>& params, bool reference);

}  // namespace frep::cpu
