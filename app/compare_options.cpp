// Threshold options: the defaults of CompareThresholds (compare.h), each settable on the
// command line; fractions lie in [0, 1], bounds are >= 0.
#include "app/compare_options.h"

#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

#include "app/options.h"
#include "image/image_io.h"

namespace frep {

namespace {

constexpr double kNoLimit = std::numeric_limits<double>::infinity();

std::string withDefault(const std::string& what, double value) {
  std::ostringstream s;
  s << what << "; default: " << value;
  return s.str();
}

}  // namespace

void addCompareOptions(CLI::App& cmd, CompareOptions& o) {
  CompareThresholds& t = o.thresholds;
  cmd.add_option("--diff", o.diffPath,
                 "write a PNG of the disagreements (mask yellow on a silhouette, red elsewhere; "
                 "depth blue; normal green; colour magenta); default: none")
      ->type_name("out.png");
  addNumber(cmd, "--max-mask", t.maxMaskFrac, 0, 1,
            withDefault("largest share of all pixels whose hit mask may differ (all on "
                        "silhouettes)",
                        t.maxMaskFrac))
      ->type_name("FRAC");
  addNumber(
      cmd, "--max-depth-rel", t.maxDepthRel, 0, kNoLimit,
      withDefault("depth bound, relative to the larger depth (pixels both hit)", t.maxDepthRel))
      ->type_name("X");
  addNumber(
      cmd, "--depth-frac", t.depthFrac, 0, 1,
      withDefault("share of pixels both hit that must be within the depth bound", t.depthFrac))
      ->type_name("F");
  addNumber(cmd, "--max-normal-deg", t.maxNormalDeg, 0, kNoLimit,
            withDefault("normal angle bound in degrees (pixels both hit)", t.maxNormalDeg))
      ->type_name("D");
  addNumber(
      cmd, "--normal-frac", t.normalFrac, 0, 1,
      withDefault("share of pixels both hit that must be within the normal bound", t.normalFrac))
      ->type_name("F");
  addNumber(cmd, "--max-color", t.maxColor, 0, kNoLimit,
            withDefault("colour bound: largest |difference| of R, G or B", t.maxColor))
      ->type_name("C");
  addNumber(cmd, "--color-frac", t.colorFrac, 0, 1,
            withDefault("share of all pixels that must be within the colour bound", t.colorFrac))
      ->type_name("F");
}

void checkDiffPath(const CompareOptions& o, const std::vector<std::string>& inputs) {
  if (o.diffPath.empty()) return;
  if (!isSupportedOutput(o.diffPath))
    throw UsageError("--diff: the diff image must end in .png or .exr, got '" + o.diffPath + "'");
  namespace fs = std::filesystem;
  auto canonical = [](const std::string& p) {
    std::error_code ec;
    fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
    return ec ? fs::path(p).lexically_normal() : c;
  };
  const fs::path diff = canonical(o.diffPath);
  for (const std::string& in : inputs)
    if (!in.empty() && canonical(in) == diff)
      throw UsageError("--diff: '" + o.diffPath +
                       "' is one of the inputs; it would be overwritten");
}

int reportComparison(const Frame& a, const Frame& b, const CompareOptions& o) {
  CompareResult r;
  try {
    r = compareFrames(a, b, o.thresholds);
  } catch (const std::invalid_argument& e) {
    std::cerr << "frep: error: " << e.what() << "\n";
    return 2;
  }
  std::cout << formatReport(r, o.thresholds);
  if (!o.diffPath.empty()) {
    try {
      writeFrame(diffImage(a, b, o.thresholds), o.diffPath);
      std::cout << "wrote " << o.diffPath << "\n";
    } catch (const ImageError& e) {
      std::cerr << "frep: error: " << e.what() << "\n";
      return 2;
    }
  }
  return r.pass() ? 0 : 1;
}

}  // namespace frep
