// The one small interface every OpenGL context path sits behind (EGL surfaceless, EGL device,
// OSMesa through a dlopen'd module, GLFW window), chosen at run time by name. The passes only
// need a current GL 4.5 core context with the glad loader pointed at it.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace frep::gpu {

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

// name: "auto" (headless: egl-device with a non-software device, else egl, else osmesa),
// "egl", "egl-device", "osmesa" or "glfw" (a hidden 64x64 window). Throws ContextError.
std::unique_ptr<Context> createContext(const std::string& name);

// The names createContext accepts.
std::vector<std::string> contextNames();

namespace detail {
std::unique_ptr<Context> createEglSurfaceless();
std::unique_ptr<Context> createEglDevice(bool requireHardware);
bool eglHardwareDeviceExists();
std::unique_ptr<Context> createOsmesa();
}  // namespace detail

}  // namespace frep::gpu
