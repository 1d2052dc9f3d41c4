// The OSMesa module: the only code that links libOSMesa. Loaded at run time (osmesa_context.cpp).
#include <GL/osmesa.h>

#include <cstdio>
#include <vector>

#include "gpu/osmesa/osmesa_api.h"

namespace {

struct Ctx {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer = std::vector<unsigned char>(16 * 16 * 4);
};

void* create(char* error, int errorSize) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         4,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         5,
                         0};
  OSMesaContext c = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!c) {
    std::snprintf(error, errorSize, "OSMesaCreateContextAttribs(GL 4.5 core) failed");
    return nullptr;
  }
  Ctx* h = new Ctx;
  h->ctx = c;
  return h;
}

int makeCurrent(void* p) {
  Ctx* h = static_cast<Ctx*>(p);
  return OSMesaMakeCurrent(h->ctx, h->buffer.data(), GL_UNSIGNED_BYTE, 16, 16) ? 1 : 0;
}

void (*getProcAddress(const char* name))() {
  return reinterpret_cast<void (*)()>(OSMesaGetProcAddress(name));
}

void destroy(void* p) {
  Ctx* h = static_cast<Ctx*>(p);
  if (OSMesaGetCurrentContext() == h->ctx) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(h->ctx);
  delete h;
}

const FrepOsmesaApi kApi = {kFrepOsmesaApiVersion, &create, &makeCurrent, &getProcAddress,
                            &destroy};

}  // namespace

extern "C" __attribute__((visibility("default"))) const FrepOsmesaApi* frep_osmesa_api() {
  return &kApi;
}
