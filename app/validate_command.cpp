// `frep validate MODEL.hf`: the same job on the GPU and the CPU backend (frames kept in
// memory), compared layer by layer as `frep compare` does.
#include <iostream>

#include "app/commands.h"
#include "image/image_io.h"

namespace frep {

CLI::App* addValidateCommand(CLI::App& app, ValidateOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "validate", "render MODEL.hf on the GPU and on the CPU backend and compare the two");
  addJobOptions(*cmd, o.job);
  addContextOption(*cmd, o.context);
  cmd->add_flag("--reference", o.reference,
                "compare the GPU against the CPU backend's reference mode (double precision, "
                "fine step); default: against the ordinary CPU backend");
  cmd->add_option("--save", o.savePrefix,
                  "also write the two renders as PREFIX.gpu.exr and PREFIX.cpu.exr; default: "
                  "none")
      ->type_name("PREFIX");
  addCompareOptions(*cmd, o.compare);
  return cmd;
}

namespace {

Frame renderOn(Backend backend, const RenderJob& job, BackendChoice choice) {
  choice.backend = backend;
  ActiveRenderer a = startRenderer(job, choice);
  std::cout << backendName(backend) << (choice.reference ? " (reference)" : "") << ": "
            << a.info.device << ", method " << a.info.methodUsed << "\n";
  return std::move(a.first);
}

}  // namespace

int runValidate(const ValidateOptions& o) {
  checkDiffPath(o.compare, {o.job.modelPath, o.job.scenePath});
  BackendChoice choice;
  choice.context = o.context;
  RenderJob job = prepareJob(o.job);

  Frame gpu = renderOn(Backend::Gpu, job, choice);
  choice.reference = o.reference;
  Frame cpu = renderOn(Backend::Cpu, job, choice);
  if (!o.savePrefix.empty()) {
    try {
      writeExr(gpu, o.savePrefix + ".gpu.exr");
      writeExr(cpu, o.savePrefix + ".cpu.exr");
    } catch (const ImageError& e) {
      throw AppError(e.what());
    }
  }
  return reportComparison(gpu, cpu, o.compare);
}

}  // namespace frep
