// The context factory and the shared part of every context: loader binding and GL strings.
#include "gpu/context.h"

#include "gpu/gl.h"

namespace frep::gpu {

namespace {
// glad keeps one set of global function pointers: remember whose they are.
const Context* gLoadedFor = nullptr;
}  // namespace

Context::~Context() {
  if (gLoadedFor == this) gLoadedFor = nullptr;
}

void Context::makeCurrent() {
  bind();
  if (gLoadedFor != this) {
    if (!gladLoadGL(loader_)) throw ContextError(kind_ + ": the GL 4.5 core loader failed");
    gLoadedFor = this;
  }
}

void Context::initGl() {
  makeCurrent();
  auto str = [](GLenum e) {
    const GLubyte* s = glGetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("(null)");
  };
  renderer_ = str(GL_RENDERER);
  version_ = str(GL_VERSION);
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 45)
    throw ContextError(kind_ + ": GL 4.5 core needed, got " + version_ + " (" + renderer_ + ")");
}

std::vector<std::string> contextNames() { return {"auto", "egl", "egl-device", "osmesa", "glfw"}; }

std::unique_ptr<Context> createGlfwContextHidden();  // glfw_context.cpp

std::unique_ptr<Context> createContext(const std::string& name) {
  if (name == "egl") return detail::createEglSurfaceless();
  if (name == "egl-device") return detail::createEglDevice(false);
  if (name == "osmesa") return detail::createOsmesa();
  if (name == "glfw") return createGlfwContextHidden();
  if (name != "auto") {
    std::string all;
    for (const auto& n : contextNames()) all += (all.empty() ? "" : ", ") + n;
    throw ContextError("unknown GL context '" + name + "' (one of: " + all + ")");
  }
  std::string why;
  try {
    if (detail::eglHardwareDeviceExists()) return detail::createEglDevice(true);
    why += "egl-device: no hardware EGL device; ";
  } catch (const ContextError& e) {
    why += std::string(e.what()) + "; ";
  }
  try {
    return detail::createEglSurfaceless();
  } catch (const ContextError& e) {
    why += std::string(e.what()) + "; ";
  }
  try {
    return detail::createOsmesa();
  } catch (const ContextError& e) {
    why += e.what();
  }
  throw ContextError("no OpenGL 4.5 context could be created: " + why);
}

}  // namespace frep::gpu
