// The ray-surface method: one type from the scene file and the command line down to both
// backends (frep::Method is this type). A renderer resolves Auto once per frame through
// hfc::chooseMethod (method_choice.h); below that point a method is one of the three
// searches, never Auto.
#pragma once

#include <initializer_list>
#include <string_view>

namespace hfc {

enum class RayMethod { Approx, Analytic, Interval, Auto };

// "approx" | "analytic" | "interval" | "auto": the scene file's and the command line's
// spelling, and what a render reports as the method used.
constexpr const char* rayMethodName(RayMethod m) {
  switch (m) {
    case RayMethod::Approx: return "approx";
    case RayMethod::Analytic: return "analytic";
    case RayMethod::Interval: return "interval";
    case RayMethod::Auto: return "auto";
  }
  return "?";
}

// The inverse of rayMethodName; false (out unchanged) for any other text.
constexpr bool parseRayMethod(std::string_view name, RayMethod& out) {
  for (RayMethod m : {RayMethod::Approx, RayMethod::Analytic, RayMethod::Interval, RayMethod::Auto})
    if (name == rayMethodName(m)) {
      out = m;
      return true;
    }
  return false;
}

}  // namespace hfc
