// EGL contexts: Mesa's surfaceless platform (the default headless path, llvmpipe here) and the
// device platform (EGL_EXT_device_enumeration: the path for a real NVIDIA GPU). Both render
// into FBOs only, so no surface is made (EGL_KHR_surfaceless_context).
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <string>
#include <vector>

#include "gpu/context.h"

namespace frep::gpu {

namespace {

std::string eglErrorText() {
  EGLint e = eglGetError();
  switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error " + std::to_string(e);
  }
}

bool hasExtension(const char* list, const char* ext) {
  if (!list) return false;
  size_t n = std::strlen(ext);
  for (const char* p = list; (p = std::strstr(p, ext)); p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

template <class F>
F eglProc(const char* name) {
  return reinterpret_cast<F>(eglGetProcAddress(name));
}

class EglContext : public Context {
 public:
  EglContext(std::string kind, EGLDisplay display, std::string detail)
      : Context(std::move(kind), reinterpret_cast<ProcAddress>(&eglGetProcAddress)),
        display_(display) {
    detail_ = std::move(detail);
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) fail("eglInitialize");
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API)");
    const EGLint ctxAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                 4,
                                 EGL_CONTEXT_MINOR_VERSION,
                                 5,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                 EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_NONE};
    EGLConfig config = nullptr;
    const char* exts = eglQueryString(display_, EGL_EXTENSIONS);
    if (!hasExtension(exts, "EGL_KHR_no_config_context")) {
      const EGLint cfgAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                                   EGL_PBUFFER_BIT, EGL_NONE};
      EGLint n = 0;
      if (!eglChooseConfig(display_, cfgAttribs, &config, 1, &n) || n < 1)
        fail("eglChooseConfig (no OpenGL config)");
    }
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, ctxAttribs);
    if (context_ == EGL_NO_CONTEXT) fail("eglCreateContext(OpenGL 4.5 core)");
    try {
      initGl();
    } catch (...) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(display_, context_);
      throw;
    }
  }
  ~EglContext() override {
    if (eglGetCurrentContext() == context_)
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
  }

 protected:
  void bind() override {
    if (eglGetCurrentContext() == context_) return;
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      fail("eglMakeCurrent (surfaceless)");
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    std::string err = eglErrorText();
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    context_ = EGL_NO_CONTEXT;
    throw ContextError(kind() + ": " + what + " failed (" + err + ")");
  }
  EGLDisplay display_;
  EGLContext context_ = EGL_NO_CONTEXT;
};

struct Device {
  EGLDeviceEXT handle;
  bool software;
  std::string name;
};

std::vector<Device> listDevices() {
  const char* clientExts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!hasExtension(clientExts, "EGL_EXT_device_enumeration") &&
      !hasExtension(clientExts, "EGL_EXT_device_base"))
    throw ContextError("egl-device: EGL_EXT_device_enumeration is not supported");
  auto queryDevices = eglProc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  auto queryString = eglProc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  if (!queryDevices || !queryString) throw ContextError("egl-device: eglQueryDevicesEXT missing");
  EGLDeviceEXT handles[16];
  EGLint n = 0;
  if (!queryDevices(16, handles, &n) || n < 1)
    throw ContextError("egl-device: no EGL devices (" + eglErrorText() + ")");
  std::vector<Device> out;
  for (EGLint i = 0; i < n; ++i) {
    const char* exts = queryString(handles[i], EGL_EXTENSIONS);
    Device d{handles[i], hasExtension(exts, "EGL_MESA_device_software"), ""};
#ifdef EGL_DRM_DEVICE_FILE_EXT
    if (hasExtension(exts, "EGL_EXT_device_drm"))
      if (const char* f = queryString(handles[i], EGL_DRM_DEVICE_FILE_EXT)) d.name = f;
#endif
    if (d.name.empty()) d.name = d.software ? "software device" : "device";
    d.name += " #" + std::to_string(i);
    out.push_back(d);
  }
  return out;
}

PFNEGLGETPLATFORMDISPLAYEXTPROC platformDisplayFn(const char* kind) {
  auto f = eglProc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (!f) throw ContextError(std::string(kind) + ": eglGetPlatformDisplayEXT missing");
  return f;
}

}  // namespace

namespace detail {

std::unique_ptr<Context> createEglSurfaceless() {
  const char* exts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!hasExtension(exts, "EGL_MESA_platform_surfaceless"))
    throw ContextError("egl: EGL_MESA_platform_surfaceless is not supported");
  EGLDisplay d =
      platformDisplayFn("egl")(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (d == EGL_NO_DISPLAY)
    throw ContextError("egl: no surfaceless display (" + eglErrorText() + ")");
  return std::make_unique<EglContext>("egl", d, "Mesa surfaceless platform");
}

bool eglHardwareDeviceExists() {
  try {
    for (const Device& d : listDevices())
      if (!d.software) return true;
  } catch (const ContextError&) {
  }
  return false;
}

std::unique_ptr<Context> createEglDevice(bool requireHardware) {
  std::vector<Device> devices = listDevices();
  std::string why;
  for (int pass = 0; pass < 2; ++pass) {  // hardware devices first, then software
    for (const Device& dev : devices) {
      if (dev.software != (pass == 1)) continue;
      if (dev.software && requireHardware) continue;
      EGLDisplay d = platformDisplayFn("egl-device")(EGL_PLATFORM_DEVICE_EXT, dev.handle, nullptr);
      if (d == EGL_NO_DISPLAY) {
        why += " " + dev.name + ": no display (" + eglErrorText() + ");";
        continue;
      }
      try {
        return std::make_unique<EglContext>("egl-device", d, "EGL " + dev.name);
      } catch (const ContextError& e) {
        why += std::string(" ") + e.what() + ";";
      }
    }
  }
  throw ContextError("egl-device: no usable EGL device:" + why);
}

}  // namespace detail

}  // namespace frep::gpu
