// The frep command: `frep render | compare | validate` (docs/frep_command.md).
#include <cstring>
#include <iostream>

#include "frep/app/commands.h"
#include "frep/app/options.h"

namespace {

void usage(std::ostream& o) {
  o << "frep: ray casting of HyperFun (FRep) models\n"
    << frep::kRenderUsage << frep::kCompareUsage << frep::kValidateUsage;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
      !std::strcmp(argv[1], "help")) {
    usage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 2 : 0;
  }
  std::string cmd = argv[1];
  const char* cmdUsage = cmd == "render" ? frep::kRenderUsage
                         : cmd == "compare" ? frep::kCompareUsage
                         : cmd == "validate" ? frep::kValidateUsage
                                             : nullptr;
  if (!cmdUsage) {
    std::cerr << "frep: unknown command '" << cmd << "'\n";
    usage(std::cerr);
    return 2;
  }
  try {
    if (cmd == "render") return frep::runRender(argc, argv);
    if (cmd == "compare") return frep::runCompare(argc, argv);
    return frep::runValidate(argc, argv);
  } catch (const frep::UsageError& e) {
    std::cerr << "frep " << cmd << ": " << e.what() << "\n" << cmdUsage;
    return 2;
  } catch (const frep::AppError& e) {
    std::cerr << "frep: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "frep: error: " << e.what() << "\n";
    return 1;
  }
}
