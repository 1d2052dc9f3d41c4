// The OSMesa fallback context, through the dlopen'd module (gpu/osmesa/osmesa_api.h). The
// module is looked up in $FREP_OSMESA_MODULE, then where the build put it, then by its name.
#include <dlfcn.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "gpu/context.h"
#include "gpu/osmesa/osmesa_api.h"

namespace frep::gpu {

namespace {

const FrepOsmesaApi* gApi = nullptr;
void (*(*gGetProc)(const char*))() = nullptr;

// glad wants a plain function pointer: forward to the module's lookup.
void (*forwardGetProc(const char* name))() { return gGetProc ? gGetProc(name) : nullptr; }

const FrepOsmesaApi* loadModule() {
  if (gApi) return gApi;
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("FREP_OSMESA_MODULE")) candidates.push_back(env);
#ifdef FREP_OSMESA_MODULE_PATH
  candidates.push_back(FREP_OSMESA_MODULE_PATH);
#endif
  candidates.push_back("libfrep_gpu_osmesa.so");
  std::string why;
  for (const std::string& path : candidates) {
    void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
      why += std::string(" ") + dlerror() + ";";
      continue;
    }
    auto entry = reinterpret_cast<const FrepOsmesaApi* (*)()>(dlsym(lib, "frep_osmesa_api"));
    const FrepOsmesaApi* api = entry ? entry() : nullptr;
    if (!api || api->version != kFrepOsmesaApiVersion) {
      why += " " + path + ": not a frep OSMesa module of this version;";
      dlclose(lib);
      continue;
    }
    gApi = api;
    gGetProc = api->getProcAddress;
    return gApi;  // kept loaded for the life of the process
  }
  throw ContextError("osmesa: cannot load the OSMesa module:" + why);
}

class OsmesaContext : public Context {
 public:
  explicit OsmesaContext(const FrepOsmesaApi* api) : Context("osmesa", &forwardGetProc), api_(api) {
    char err[256] = "";
    handle_ = api_->create(err, sizeof err);
    if (!handle_) throw ContextError(std::string("osmesa: ") + err);
    detail_ = "OSMesa (dlopen'd module)";
    try {
      initGl();
    } catch (...) {
      api_->destroy(handle_);
      throw;
    }
  }
  ~OsmesaContext() override {
    if (handle_) api_->destroy(handle_);
  }

 protected:
  void bind() override {
    if (!api_->makeCurrent(handle_)) throw ContextError("osmesa: OSMesaMakeCurrent failed");
  }

 private:
  const FrepOsmesaApi* api_;
  void* handle_ = nullptr;
};

}  // namespace

namespace detail {
std::unique_ptr<Context> createOsmesa() { return std::make_unique<OsmesaContext>(loadModule()); }
}  // namespace detail

}  // namespace frep::gpu
