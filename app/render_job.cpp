// prepareJob: scene lookup (--scene, else MODEL.scene beside the model or in ../scenes), the
// overrides (read by the scene file's own parsers), then hfc::compileFile, then the auto
// framing (render/auto_frame.h) when the scene gives no camera.
#include "app/render_job.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <tuple>

#include "app/app_error.h"
#include "app/options.h"
#include "hfc/compile.h"
#include "render/auto_frame.h"
#include "render/scene_file.h"

namespace frep {

void addJobOptions(CLI::App& cmd, JobOptions& o) {
  cmd.add_option("MODEL", o.modelPath, "the HyperFun model (.hf) to compile and render")
      ->required()
      ->type_name("FILE");
  cmd.add_option("--scene", o.scenePath,
                 "scene file (docs/scene_format.md); default: MODEL.scene beside the model or "
                 "in ../scenes/, else the built-in defaults")
      ->type_name("FILE");
  addParsed(
      cmd, "--size", o.size,
      [](const std::string& v) {
        std::pair<int, int> wh;
        parseSize(v, wh.first, wh.second);
        return wh;
      },
      "image size in pixels, e.g. 640x480; default: the scene's (256x256 without one)")
      ->type_name("WxH");
  addParsed(cmd, "--method", o.method, parseMethodName,
            "ray method: approx (sign search), analytic (polynomial roots), interval or auto; "
            "default: the scene's (approx without one)")
      ->type_name("NAME");
  addParsed(
      cmd, "--param", o.params,
      [](const std::string& v) {
        Scene s;  // read with the scene file's own `param` setter
        applySceneSetting(s, "param", v);
        return s.params;
      },
      "values of a[1],a[2],... (missing ones are 0); default: the scene's (all 0 "
      "without one)")
      ->type_name("a1,a2,...");
  cmd.add_option("--object", o.object,
                 "object of the model file to compile; default: my_model if present, else the "
                 "first object")
      ->type_name("NAME");
}

namespace {

hfc::Program compileModel(const std::string& path, const std::string& object) {
  hfc::CompileOptions opts;
  opts.objectName = object;
  hfc::CompiledModel m = hfc::compileFile(path, opts);
  int errors = 0;
  for (const hfc::Diagnostic& d : m.diagnostics) {
    std::cerr << hfc::formatDiagnostic(d);
    if (d.severity == hfc::Diagnostic::Severity::Error) ++errors;
  }
  if (!m.ok)
    throw AppError(path + ": " + std::to_string(errors ? errors : 1) +
                   " error(s); nothing rendered");
  return std::move(m.program);
}

}  // namespace

RenderJob prepareJob(const JobOptions& o) {
  RenderJob job;
  job.modelPath = o.modelPath;
  {
    std::ifstream probe(job.modelPath);
    if (!probe)
      throw AppError("cannot read model '" + job.modelPath + "': " + std::strerror(errno));
    if (std::filesystem::is_directory(job.modelPath))
      throw AppError("cannot read model '" + job.modelPath + "': it is a directory");
  }
  job.scenePath = o.scenePath.empty() ? findSceneFor(job.modelPath) : o.scenePath;
  try {
    if (!job.scenePath.empty()) job.scene = loadSceneFile(job.scenePath);
  } catch (const SceneError& e) {
    throw AppError(e.what());
  }
  if (o.size) std::tie(job.scene.width, job.scene.height) = *o.size;
  if (o.method) job.scene.method.method = *o.method;
  if (o.params) job.scene.params = *o.params;
  job.scene.modelPath = job.modelPath;
  job.program = compileModel(job.modelPath, o.object);
  if (job.scene.camera.autoFrame) {
    job.framing = findFraming(job.program, job.scene);
    job.framed = true;
    applyFraming(job.scene, job.framing);
    std::cout << describeFraming(job.framing) << "\n";
  }
  if (static_cast<int>(job.scene.params.size()) > job.program.aDim)
    std::cerr << "frep: warning: " << job.scene.params.size()
              << " parameters given, the model uses " << job.program.aDim << " (a["
              << job.program.aDim << "]); the rest are ignored\n";
  return job;
}

}  // namespace frep
