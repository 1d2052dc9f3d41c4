// Args: a deliberately small parser; every option must be declared by its command.
#include "frep/app/options.h"

#include <charconv>
#include <cmath>

namespace frep {

Args::Args(int argc, char** argv, int first, const OptionSpec& spec) {
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    if (a.size() < 2 || a[0] != '-' || (a[1] != '-' && a != "-o")) {
      positional_.push_back(a);
      continue;
    }
    std::string name = a, value;
    bool inlineValue = false;
    if (size_t eq = a.find('='); eq != std::string::npos) {
      name = a.substr(0, eq);
      value = a.substr(eq + 1);
      inlineValue = true;
    }
    if (spec.flags.count(name)) {
      if (inlineValue) throw UsageError("option " + name + " takes no value");
      values_[name] = "";
    } else if (spec.withValue.count(name)) {
      if (!inlineValue) {
        if (i + 1 >= argc) throw UsageError("option " + name + " needs a value");
        value = argv[++i];
      }
      values_[name] = value;
    } else {
      throw UsageError("unknown option " + name);
    }
  }
}

std::string Args::get(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

double Args::getDouble(const std::string& name, double fallback) const {
  if (!has(name)) return fallback;
  std::string v = get(name);
  double d = 0;
  auto r = std::from_chars(v.data(), v.data() + v.size(), d);
  if (r.ec != std::errc() || r.ptr != v.data() + v.size() || !std::isfinite(d))
    throw UsageError("option " + name + ": '" + v + "' is not a number");
  return d;
}

int Args::getInt(const std::string& name, int fallback, int lo, int hi) const {
  if (!has(name)) return fallback;
  std::string v = get(name);
  int n = 0;
  auto r = std::from_chars(v.data(), v.data() + v.size(), n);
  if (r.ec != std::errc() || r.ptr != v.data() + v.size())
    throw UsageError("option " + name + ": '" + v + "' is not an integer");
  if (n < lo || n > hi)
    throw UsageError("option " + name + ": " + v + " is out of range [" + std::to_string(lo) +
                     ", " + std::to_string(hi) + "]");
  return n;
}

}  // namespace frep
