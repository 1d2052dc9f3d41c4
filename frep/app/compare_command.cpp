// `frep compare A.exr B.exr`: the layer comparison of compare.h on two EXR files.
#include <iostream>

#include "frep/app/commands.h"
#include "frep/app/compare_options.h"
#include "frep/image/image_io.h"

namespace frep {

const char* const kCompareUsage =
    "usage: frep compare A.exr B.exr [--diff out.png] [--max-mask FRAC] [--max-depth-rel X]\n"
    "                    [--depth-frac F] [--max-normal-deg D] [--normal-frac F]\n"
    "                    [--max-color C] [--color-frac F]\n";

int runCompare(int argc, char** argv) {
  OptionSpec spec;
  addCompareOptions(spec);
  Args args(argc, argv, 2, spec);
  if (args.positional().size() != 2) throw UsageError("expected two EXR files");
  CompareThresholds t = compareThresholds(args);
  Frame a, b;
  try {
    a = readExr(args.positional()[0]);
    b = readExr(args.positional()[1]);
  } catch (const ImageError& e) {
    std::cerr << "frep: error: " << e.what() << "\n";
    return 2;
  }
  return reportComparison(a, b, t, args.get("--diff"));
}

}  // namespace frep
