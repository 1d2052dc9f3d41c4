// Run-time choice of the interpreter variant: cpuid via GCC's __builtin_cpu_supports, with
// FREP_BATCH_ISA=avx512|avx2|generic to force one (for tests and benchmarks).
#include <cstdlib>
#include <cstring>

#include "hfc/batch/run_tape.h"

namespace hfc::batch {

namespace {
struct Choice {
  RunFn fn;
  const char* name;
};

Choice choose() {
  __builtin_cpu_init();
  const bool has512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                      __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
  const bool has2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  const char* want = std::getenv("FREP_BATCH_ISA");
  if (want && std::strcmp(want, "generic") == 0) return {generic::runTape, "generic"};
  if (want && std::strcmp(want, "avx2") == 0 && has2) return {avx2::runTape, "avx2"};
  if (has512 && !(want && std::strcmp(want, "avx2") == 0)) return {avx512::runTape, "avx512"};
  if (has2) return {avx2::runTape, "avx2"};
  return {generic::runTape, "generic"};
}

const Choice& choice() {
  static const Choice c = choose();
  return c;
}
}  // namespace

RunFn selectRunner() { return choice().fn; }
const char* selectedIsaName() { return choice().name; }

}  // namespace hfc::batch
