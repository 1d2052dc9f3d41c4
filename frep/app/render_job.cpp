// prepareJob: scene lookup (--scene, else MODEL.scene beside the model or in ../scenes), the
// overrides through the scene file's own setters, then hfc::compileFile.
#include "frep/app/render_job.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "frep/app/commands.h"
#include "frep/scene/scene_file.h"

#ifdef FREP_HAVE_HFC
#include "hfc/compile.h"
#endif

namespace frep {

void addJobOptions(OptionSpec& spec) {
  spec.withValue.insert({"--scene", "--size", "--method", "--param", "--object"});
}

namespace {

void applyOverride(Scene& scene, const Args& args, const std::string& option, const std::string& key) {
  if (!args.has(option)) return;
  try {
    applySceneSetting(scene, key, args.get(option));
  } catch (const std::invalid_argument& e) {
    throw UsageError(option + ": " + e.what());
  }
}

hfc::Program compileModel(const std::string& path, const std::string& object) {
#ifdef FREP_HAVE_HFC
  hfc::CompileOptions opts;
  opts.objectName = object;
  hfc::CompiledModel m = hfc::compileFile(path, opts);
  int errors = 0;
  for (const hfc::Diagnostic& d : m.diagnostics) {
    std::cerr << hfc::formatDiagnostic(d);
    if (d.severity == hfc::Diagnostic::Severity::Error) ++errors;
  }
  if (!m.ok)
    throw AppError(path + ": " + std::to_string(errors ? errors : 1) + " error(s); nothing rendered");
  return std::move(m.program);
#else
  (void)object;
  throw AppError("this frep was built without the HyperFun compiler (target hfc_lower)");
#endif
}

}  // namespace

RenderJob prepareJob(const Args& args) {
  if (args.positional().size() != 1) throw UsageError("expected exactly one MODEL.hf");
  RenderJob job;
  job.modelPath = args.positional()[0];
  {
    std::ifstream probe(job.modelPath);
    if (!probe) throw AppError("cannot read model '" + job.modelPath + "': " + std::strerror(errno));
    if (std::filesystem::is_directory(job.modelPath))
      throw AppError("cannot read model '" + job.modelPath + "': it is a directory");
  }
  job.scenePath = args.has("--scene") ? args.get("--scene") : findSceneFor(job.modelPath);
  try {
    if (!job.scenePath.empty()) job.scene = loadSceneFile(job.scenePath);
  } catch (const SceneError& e) {
    throw AppError(e.what());
  }
  applyOverride(job.scene, args, "--size", "size");
  applyOverride(job.scene, args, "--method", "method");
  applyOverride(job.scene, args, "--param", "param");
  job.scene.modelPath = job.modelPath;
  job.program = compileModel(job.modelPath, args.get("--object"));
  if (static_cast<int>(job.scene.params.size()) > job.program.aDim)
    std::cerr << "frep: warning: " << job.scene.params.size() << " parameters given, the model uses "
              << job.program.aDim << " (a[" << job.program.aDim << "]); the rest are ignored\n";
  return job;
}

}  // namespace frep
