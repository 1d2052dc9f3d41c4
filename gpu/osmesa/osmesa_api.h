// The C interface of the OSMesa module (libfrep_gpu_osmesa.so). OSMesa must never share one
// link with libOpenGL/libGL (its gl* entry points would go to the wrong dispatcher), so it
// lives in its own shared module that frep_gpu_context loads with dlopen at run time.
#pragma once

extern "C" {

struct FrepOsmesaApi {
  int version;  // kFrepOsmesaApiVersion
  // Creates a GL 4.5 core context with a small RGBA buffer; null and a message on failure.
  void* (*create)(char* error, int errorSize);
  int (*makeCurrent)(void* context);  // 1 on success
  void (*(*getProcAddress)(const char* name))();
  void (*destroy)(void* context);
};

// The one exported symbol.
const FrepOsmesaApi* frep_osmesa_api();
}

constexpr int kFrepOsmesaApiVersion = 1;
