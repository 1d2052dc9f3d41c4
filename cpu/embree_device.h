// The Embree device, with the one error callback that translates Embree's errors into
// frep::RenderError at the boundary (errors are recorded in the callback and thrown by
// check(), never thrown through Embree's C frames).
#pragma once

#include <embree3/rtcore.h>

#include <mutex>
#include <string>

namespace frep::cpu {

class EmbreeDevice {
 public:
  EmbreeDevice();  // throws RenderError when no device can be made
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDevice get() const { return device_; }
  // Throws RenderError("Embree: <what>: <error>") when an error was recorded since the last
  // check, and clears it.
  void check(const char* what);
  static const char* version() { return RTC_VERSION_STRING; }

 private:
  static void onError(void* self, RTCError code, const char* message);
  RTCDevice device_ = nullptr;
  std::mutex mutex_;
  std::string error_;
};

// Embree's name for an error code.
const char* embreeErrorName(RTCError code);

}  // namespace frep::cpu
