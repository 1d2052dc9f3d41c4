// `frep validate MODEL.hf`: the same job on the GPU and the CPU backend (frames kept in
// memory), compared layer by layer as `frep compare` does.
#include <iostream>

#include "frep/app/backend.h"
#include "frep/app/commands.h"
#include "frep/app/compare_options.h"
#include "frep/app/render_job.h"
#include "frep/image/image_io.h"

namespace frep {

const char* const kValidateUsage =
    "usage: frep validate MODEL.hf [--scene FILE] [--size WxH] [--method NAME] [--param a1,...]\n"
    "                     [--context auto|egl|egl-device|osmesa] [--reference] [--save PREFIX]\n"
    "                     [--diff out.png] [threshold options of frep compare]\n"
    "  GPU against CPU; with --reference, GPU against the CPU reference mode.\n";

namespace {

Frame renderOn(const std::string& backend, const RenderJob& job, BackendChoice choice) {
  choice.backend = backend;
  ActiveRenderer a = startRenderer(job, choice);
  std::cout << backend << (choice.reference ? " (reference)" : "") << ": " << a.info.device
            << ", method " << a.info.methodUsed << "\n";
  return std::move(a.first);
}

}  // namespace

int runValidate(int argc, char** argv) {
  OptionSpec spec;
  addJobOptions(spec);
  addCompareOptions(spec);
  spec.withValue.insert({"--context", "--save"});
  spec.flags.insert("--reference");
  Args args(argc, argv, 2, spec);
  CompareThresholds t = compareThresholds(args);
  BackendChoice choice;
  choice.context = args.get("--context", "auto");
  RenderJob job = prepareJob(args);

  Frame gpu = renderOn("gpu", job, choice);
  choice.reference = args.has("--reference");
  Frame cpu = renderOn("cpu", job, choice);
  if (args.has("--save")) {
    try {
      writeExr(gpu, args.get("--save") + ".gpu.exr");
      writeExr(cpu, args.get("--save") + ".cpu.exr");
    } catch (const ImageError& e) {
      throw AppError(e.what());
    }
  }
  return reportComparison(gpu, cpu, t, args.get("--diff"));
}

}  // namespace frep
