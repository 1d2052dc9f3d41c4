// Embree device creation and error translation (see embree_device.h).
#include "cpu/embree_device.h"

#include "render/renderer.h"

namespace frep::cpu {

const char* embreeErrorName(RTCError code) {
  switch (code) {
    case RTC_ERROR_NONE: return "no error";
    case RTC_ERROR_UNKNOWN: return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT: return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU: return "unsupported CPU";
    case RTC_ERROR_CANCELLED: return "cancelled";
  }
  return "unrecognised error";
}

void EmbreeDevice::onError(void* self, RTCError code, const char* message) {
  auto* dev = static_cast<EmbreeDevice*>(self);
  std::lock_guard<std::mutex> lock(dev->mutex_);
  if (!dev->error_.empty()) dev->error_ += "; ";
  dev->error_ += embreeErrorName(code);
  if (message && *message) dev->error_ += std::string(" (") + message + ")";
}

EmbreeDevice::EmbreeDevice() {
  device_ = rtcNewDevice("verbose=0");
  if (!device_) {
    RTCError code = rtcGetDeviceError(nullptr);
    throw RenderError(std::string("Embree: cannot create a device: ") + embreeErrorName(code));
  }
  rtcSetDeviceErrorFunction(device_, &EmbreeDevice::onError, this);
}

EmbreeDevice::~EmbreeDevice() {
  if (device_) rtcReleaseDevice(device_);
}

void EmbreeDevice::check(const char* what) {
  std::string err;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    err.swap(error_);
  }
  if (!err.empty()) throw RenderError(std::string("Embree: ") + what + ": " + err);
}

}  // namespace frep::cpu
