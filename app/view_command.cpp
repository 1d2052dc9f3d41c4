// `frep view`: loads the job as `frep render` does, picks the backend (auto as for render)
// and hands the viewer a loader for reloads and a renderer factory for its render thread.
#include "app/view_command.h"

#include <fstream>
#include <iostream>
#include <sstream>

#include "app/compare.h"
#include "app/options.h"
#include "cpu/cpu_renderer.h"
#include "gpu/gpu_renderer.h"
#include "viewer/viewer.h"

namespace frep {

CLI::App* addViewCommand(CLI::App& app, ViewOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "view", "open MODEL.hf in an interactive window (orbit, parameters, time, live reload)");
  addJobOptions(*cmd, o.job);
  addBackendOptions(*cmd, o.backend);
  cmd->add_option("--script", o.scriptPath,
                  "run the commands of FILE (docs/viewer.md), then quit; default: interactive")
      ->type_name("FILE");
  addNumber(*cmd, "--target-ms", o.targetMs, 0.001, 10000,
            "frame time the adaptive scale aims at while the view moves; default: 33");
  cmd->add_flag("--no-panel", o.noPanel, "no ImGui panel over the image; default: the panel");
  return cmd;
}

namespace {

viewer::LoadedModel load(const JobOptions& o) {
  RenderJob job = prepareJob(o);
  viewer::LoadedModel m;
  m.scene = std::move(job.scene);
  m.program = std::move(job.program);
  m.modelPath = job.modelPath;
  m.scenePath = job.scenePath;
  m.framed = job.framed;
  m.framing = job.framing;
  return m;
}

// backend: Gpu or Cpu. The GPU backend makes its own (headless) context on the calling thread.
std::unique_ptr<Renderer> makeBackend(Backend backend, const BackendChoice& choice,
                                      const hfc::Program& p, const std::string& modelPath) {
  if (backend == Backend::Gpu) {
    GpuOptions g;
    g.context = choice.context;
    return makeGpuRenderer(p, modelPath, g);
  }
  cpu::CpuOptions c;
  c.reference = choice.reference;
  return cpu::makeCpuRenderer(p, c);
}

std::string readText(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

int runView(const ViewOptions& o) {
  BackendChoice choice = resolveBackendChoice(o.backend);
  viewer::LoadedModel model = load(o.job);
  Backend backend = choice.backend;
  std::string why = "as asked (--backend " + std::string(backendName(backend)) + ")";
  if (backend == Backend::Auto) {
    AutoChoice a = chooseAutoBackend(choice.context);
    backend = a.backend;
    why = a.reason;
  }
  std::cout << "backend choice: " << backendName(backend) << ": " << why << "\n";
  std::cout.flush();

  viewer::ViewerOptions vo;
  vo.scriptPath = o.scriptPath;
  vo.targetMs = o.targetMs;
  vo.backend = backendName(backend);
  vo.backendWhy = why;
  vo.panel = !o.noPanel;
  if (!model.scenePath.empty()) vo.sceneFileText = readText(model.scenePath);
  JobOptions reloadJob = o.job;
  reloadJob.scenePath = model.scenePath;
  viewer::RendererFactory factory = [backend, choice](const hfc::Program& p,
                                                      const std::string& modelPath) {
    return makeBackend(backend, choice, p, modelPath);
  };
  // The compare view: the other backend, compared as frep compare does.
  const Backend other = backend == Backend::Gpu ? Backend::Cpu : Backend::Gpu;
  vo.compareBackend = backendName(other);
  vo.compareFactory = [other, choice](const hfc::Program& p, const std::string& modelPath) {
    return makeBackend(other, choice, p, modelPath);
  };
  vo.compare = [](const Frame& a, const Frame& b, Frame& diff, bool& pass) {
    CompareThresholds t;
    CompareResult r = compareFrames(a, b, t);
    diff = diffImage(a, b, t);
    pass = r.pass();
    return formatReport(r, t);
  };
  return viewer::runViewer(
      vo, std::move(model), [reloadJob] { return load(reloadJob); }, std::move(factory));
}

}  // namespace frep
