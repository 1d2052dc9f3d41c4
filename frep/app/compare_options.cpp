// Threshold options: the validation defaults (compare.h), each settable on the command line.
#include "frep/app/compare_options.h"

#include <iostream>

#include "frep/image/image_io.h"

namespace frep {

void addCompareOptions(OptionSpec& spec) {
  spec.withValue.insert({"--diff", "--max-mask", "--max-depth-rel", "--depth-frac",
                         "--max-normal-deg", "--normal-frac", "--max-color", "--color-frac"});
}

namespace {
double fraction(const Args& args, const std::string& name, double fallback) {
  double v = args.getDouble(name, fallback);
  if (v < 0 || v > 1) throw UsageError("option " + name + ": expected a fraction in [0, 1]");
  return v;
}
double positive(const Args& args, const std::string& name, double fallback) {
  double v = args.getDouble(name, fallback);
  if (v < 0) throw UsageError("option " + name + ": expected a value >= 0");
  return v;
}
}  // namespace

CompareThresholds compareThresholds(const Args& args) {
  CompareThresholds t;
  t.maxMaskFrac = fraction(args, "--max-mask", t.maxMaskFrac);
  t.maxDepthRel = positive(args, "--max-depth-rel", t.maxDepthRel);
  t.depthFrac = fraction(args, "--depth-frac", t.depthFrac);
  t.maxNormalDeg = positive(args, "--max-normal-deg", t.maxNormalDeg);
  t.normalFrac = fraction(args, "--normal-frac", t.normalFrac);
  t.maxColor = positive(args, "--max-color", t.maxColor);
  t.colorFrac = fraction(args, "--color-frac", t.colorFrac);
  return t;
}

int reportComparison(const Frame& a, const Frame& b, const CompareThresholds& t,
                     const std::string& diffPath) {
  CompareResult r;
  try {
    r = compareFrames(a, b, t);
  } catch (const std::invalid_argument& e) {
    std::cerr << "frep: error: " << e.what() << "\n";
    return 2;
  }
  std::cout << formatReport(r, t);
  if (!diffPath.empty()) {
    try {
      writeFrame(diffImage(a, b, t), diffPath);
      std::cout << "wrote " << diffPath << "\n";
    } catch (const ImageError& e) {
      std::cerr << "frep: error: " << e.what() << "\n";
      return 2;
    }
  }
  return r.pass() ? 0 : 1;
}

}  // namespace frep
