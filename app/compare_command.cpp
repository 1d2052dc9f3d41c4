// `frep compare A.exr B.exr`: the layer comparison of compare.h on two EXR files.
#include <iostream>

#include "app/commands.h"
#include "image/image_io.h"

namespace frep {

CLI::App* addCompareCommand(CLI::App& app, CompareCommandOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "compare", "compare two EXR renders layer by layer (hit mask, depth, normal, colour)");
  cmd->add_option("A", o.pathA, "the first EXR image (the reference of the diff image)")
      ->required()
      ->type_name("A.exr");
  cmd->add_option("B", o.pathB, "the second EXR image, of the same size")
      ->required()
      ->type_name("B.exr");
  addCompareOptions(*cmd, o.compare);
  return cmd;
}

int runCompare(const CompareCommandOptions& o) {
  checkDiffPath(o.compare, {o.pathA, o.pathB});
  Frame a, b;
  try {
    a = readExr(o.pathA);
    b = readExr(o.pathB);
  } catch (const ImageError& e) {
    std::cerr << "frep: error: " << e.what() << "\n";
    return 2;
  }
  return reportComparison(a, b, o.compare);
}

}  // namespace frep
