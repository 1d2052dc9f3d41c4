// The one small interface every OpenGL context path sits behind (EGL surfaceless, EGL device,
// OSMesa through a dlopen'd module, GLFW window), chosen at run time by kind. The passes only
// need a current GL 4.5 core context with the glad loader pointed at it.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace frep::gpu {

// The context paths: Auto tries the headless ones (egl-device with a non-software device, else
// egl, else osmesa); Glfw is a hidden 64x64 window.
enum class ContextKind { Auto, Egl, EglDevice, Osmesa, Glfw };

// No context could be made (the message lists what each path said).
struct ContextError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Context {
 public:
  virtual ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // Makes this context current on the calling thread and points the GL loader at it.
  void makeCurrent();

  const std::string& kind() const { return kind_; }  // "egl", "egl-device", "osmesa", "glfw"
  const std::string& glRenderer() const { return renderer_; }  // GL_RENDERER
  const std::string& glVersion() const { return version_; }    // GL_VERSION
  const std::string& detail() const { return detail_; }        // e.g. which EGL device

 protected:
  using ProcAddress = void (*(*)(const char*))();
  Context(std::string kind, ProcAddress loader) : kind_(std::move(kind)), loader_(loader) {}
  // Platform part of makeCurrent; throws ContextError on failure.
  virtual void bind() = 0;
  // Called by implementations once the platform context exists: loads GL, reads the strings.
  void initGl();
  std::string detail_;

 private:
  std::string kind_, renderer_, version_;
  ProcAddress loader_;
};

// Throws ContextError naming what each tried path said.
std::unique_ptr<Context> createContext(ContextKind kind);

// "auto", "egl", "egl-device", "osmesa", "glfw": the names of the kinds (Context::kind()).
const char* contextKindName(ContextKind kind);
// The inverse; throws ContextError listing the names on an unknown one.
ContextKind parseContextKind(const std::string& name);

// Every kind, in the order of the enum.
std::vector<ContextKind> contextKinds();

namespace detail {
std::unique_ptr<Context> createEglSurfaceless();
std::unique_ptr<Context> createEglDevice(bool requireHardware);
bool eglHardwareDeviceExists();
std::unique_ptr<Context> createOsmesa();
}  // namespace detail

}  // namespace frep::gpu
