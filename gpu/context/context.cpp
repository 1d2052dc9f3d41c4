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

std::vector<ContextKind> contextKinds() {
  return {ContextKind::Auto, ContextKind::Egl, ContextKind::EglDevice, ContextKind::Osmesa,
          ContextKind::Glfw};
}

const char* contextKindName(ContextKind kind) {
  switch (kind) {
    case ContextKind::Auto: return "auto";
    case ContextKind::Egl: return "egl";
    case ContextKind::EglDevice: return "egl-device";
    case ContextKind::Osmesa: return "osmesa";
    case ContextKind::Glfw: return "glfw";
  }
  return "?";
}

ContextKind parseContextKind(const std::string& name) {
  std::string all;
  for (ContextKind k : contextKinds()) {
    if (name == contextKindName(k)) return k;
    all += (all.empty() ? "" : ", ") + std::string(contextKindName(k));
  }
  throw ContextError("unknown GL context '" + name + "' (one of: " + all + ")");
}

std::unique_ptr<Context> createGlfwContextHidden();  // glfw_context.cpp

namespace {
std::unique_ptr<Context> createHeadless() {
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
}  // namespace

std::unique_ptr<Context> createContext(ContextKind kind) {
  switch (kind) {
    case ContextKind::Auto: return createHeadless();
    case ContextKind::Egl: return detail::createEglSurfaceless();
    case ContextKind::EglDevice: return detail::createEglDevice(false);
    case ContextKind::Osmesa: return detail::createOsmesa();
    case ContextKind::Glfw: return createGlfwContextHidden();
  }
  throw ContextError("unknown GL context kind " + std::to_string(static_cast<int>(kind)));
}

}  // namespace frep::gpu
