// chooseSimdLevel: cpuid through GCC's __builtin_cpu_supports, and the override variable.
#include "hfc/batch/simd_variant.h"

#include <cstdlib>
#include <cstring>

namespace hfc {

SimdLevel chooseSimdLevel(const char* envVar) {
  __builtin_cpu_init();
  const char* want = std::getenv(envVar);
  if (want && std::strcmp(want, "avx512") != 0 && std::strcmp(want, "avx2") != 0 &&
      std::strcmp(want, "generic") != 0)
    want = nullptr;
  auto asked = [&](const char* isa) { return !want || std::strcmp(want, isa) == 0; };
  const bool has512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                      __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq");
  const bool has2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (has512 && asked("avx512")) return SimdLevel::Avx512;
  if (has2 && (asked("avx2") || (want && std::strcmp(want, "avx512") == 0))) return SimdLevel::Avx2;
  return SimdLevel::Generic;
}

const char* simdLevelName(SimdLevel level) {
  switch (level) {
    case SimdLevel::Avx512: return "avx512";
    case SimdLevel::Avx2: return "avx2";
    case SimdLevel::Generic: return "generic";
  }
  return "generic";
}

}  // namespace hfc
