// The backends of the known-answer suites: the CPU (Embree) and GPU (OpenGL) renderers, the
// GPU one in the context Auto picks, available wherever a GL context can be made.
#include "tests/renderer/backend.h"

#include <stdexcept>

#include "cpu/cpu_renderer.h"
#include "gpu/context.h"
#include "gpu/gpu_renderer.h"

namespace frep::test {
namespace {

// Why no GL context can be made here (empty when one can); tried once per process.
const std::string& noGlContext() {
  static const std::string why = [] {
    try {
      gpu::createContext(gpu::ContextKind::Auto);
      return std::string();
    } catch (const gpu::ContextError& e) {
      return std::string(e.what());
    }
  }();
  return why;
}

}  // namespace

const std::vector<Backend>& allBackends() {
  static const std::vector<Backend> all = {
      {"cpu", [] { return std::string(); },
       [](const hfc::Program& p, const std::string&) { return makeCpuRenderer(p, CpuOptions{}); }},
      {"gpu", [] { return noGlContext(); },
       [](const hfc::Program& p, const std::string& file) {
         GpuOptions o;
         o.context = gpu::ContextKind::Auto;
         return makeGpuRenderer(p, file, o);
       }},
  };
  return all;
}

const Backend& backendNamed(const std::string& name) {
  for (const Backend& b : allBackends())
    if (b.name == name) return b;
  throw std::out_of_range("no backend named " + name);
}

void skipUnlessAvailable(const Backend& b) {
  const std::string why = b.unavailable();
  if (!why.empty()) GTEST_SKIP() << "no GL context for the " << b.name << " backend: " << why;
}

}  // namespace frep::test
