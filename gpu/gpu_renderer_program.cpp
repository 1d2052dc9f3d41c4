// makeGpuRenderer from the IR: emits the GLSL with hfc's emitter (built only when it exists).
#include "gpu/gpu_renderer.h"

namespace frep {

std::unique_ptr<Renderer> makeGpuRenderer(const hfc::Program& program, const std::string& modelFile,
                                          const GpuOptions& opts) {
  hfc::GlslOptions go;
  go.loopCap = program.loopCap;
  hfc::GlslModel model = hfc::emitGlsl(program, go);
  if (!modelFile.empty()) model.file = modelFile;
  if (model.file.empty()) model.file = program.file;
  return makeGpuRendererFromGlsl(model, opts);
}

}  // namespace frep
