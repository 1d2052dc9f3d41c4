// Number options: read with std::from_chars (no locale, no trailing text), then range-checked.
#include "app/options.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace frep {

namespace {

std::string rangeText(double lo, double hi) {
  std::ostringstream s;
  if (std::isinf(hi))
    s << ">= " << lo;
  else
    s << "in [" << lo << ", " << hi << "]";
  return s.str();
}

}  // namespace

CLI::Option* addNumber(CLI::App& cmd, const std::string& name, double& target, double lo, double hi,
                       const std::string& description) {
  auto parse = [lo, hi](const std::string& v) {
    double d = 0;
    auto r = std::from_chars(v.data(), v.data() + v.size(), d);
    if (r.ec != std::errc() || r.ptr != v.data() + v.size() || !std::isfinite(d))
      throw std::invalid_argument("'" + v + "' is not a number");
    if (d < lo || d > hi)
      throw std::invalid_argument("expected a value " + rangeText(lo, hi) + ", got " + v);
    return d;
  };
  return addParsed(cmd, name, target, parse, description)->type_name("NUMBER");
}

CLI::Option* addInteger(CLI::App& cmd, const std::string& name, int& target, int lo, int hi,
                        const std::string& description) {
  auto parse = [lo, hi](const std::string& v) {
    int n = 0;
    auto r = std::from_chars(v.data(), v.data() + v.size(), n);
    if (r.ec != std::errc() || r.ptr != v.data() + v.size())
      throw std::invalid_argument("'" + v + "' is not an integer");
    if (n < lo || n > hi)
      throw std::invalid_argument(v + " is out of range [" + std::to_string(lo) + ", " +
                                  std::to_string(hi) + "]");
    return n;
  };
  return addParsed(cmd, name, target, parse, description)->type_name("N");
}

}  // namespace frep
