// The probes of machine_ceiling.h: each loop runs long enough on this thread's CPU clock to
// read past timer noise, and keeps its results live so the compiler drops none of the work.
#include "bench/eval/machine_ceiling.h"

#include <immintrin.h>

#include <ctime>

namespace frep::bench {

namespace {

double threadSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

constexpr int kLanes = 256;  // one interpreter register of the common chunk size
alignas(64) float regA[kLanes], regB[kLanes], regD[kLanes];

// Cycles per vector of `body` (one pass over a 256-lane register per call).
template <class Body>
double cyclesPerVector(Body body, double clockMHz, int vectorsPerPass) {
  for (int i = 0; i < kLanes; ++i) regA[i] = 1.0f + i * 0.01f, regB[i] = 2.0f + i * 0.003f;
  const long passes = 200000;
  const double t0 = threadSeconds();
  for (long p = 0; p < passes; ++p) {
    body();
    asm volatile("" ::: "memory");
  }
  return (threadSeconds() - t0) * clockMHz * 1e6 / (passes * vectorsPerPass);
}

// Eight independent chains, more than the adders' latency times their count needs.
__attribute__((target("avx2"))) double registerAdds(double clockMHz) {
  const __m256 d = _mm256_set1_ps(1e-9f);
  __m256 a0 = _mm256_set1_ps(1.0f), a1 = a0, a2 = a0, a3 = a0, a4 = a0, a5 = a0, a6 = a0, a7 = a0;
  const long n = 50000000;
  const double t0 = threadSeconds();
  for (long i = 0; i < n; ++i)
    asm volatile(
        "vaddps %8, %0, %0\n\tvaddps %8, %1, %1\n\tvaddps %8, %2, %2\n\tvaddps %8, %3, %3\n\t"
        "vaddps %8, %4, %4\n\tvaddps %8, %5, %5\n\tvaddps %8, %6, %6\n\tvaddps %8, %7, %7"
        : "+x"(a0), "+x"(a1), "+x"(a2), "+x"(a3), "+x"(a4), "+x"(a5), "+x"(a6), "+x"(a7)
        : "x"(d));
  const double cycles = (threadSeconds() - t0) * clockMHz * 1e6;
  return 8.0 * 8.0 * n / cycles;
}

// Cycles per vector of eight independent divides (square roots with sqrt set) in registers.
__attribute__((target("avx2"))) double registerDivider(double clockMHz, bool sqrt) {
  const __m256 d = _mm256_set1_ps(1.0000001f);
  __m256 a0 = _mm256_set1_ps(1.0f), a1 = a0, a2 = a0, a3 = a0, a4 = a0, a5 = a0, a6 = a0, a7 = a0;
  const long n = 5000000;
  const double t0 = threadSeconds();
  for (long i = 0; i < n; ++i) {
    if (sqrt)
      asm volatile(
          "vsqrtps %0, %0\n\tvsqrtps %1, %1\n\tvsqrtps %2, %2\n\tvsqrtps %3, %3\n\t"
          "vsqrtps %4, %4\n\tvsqrtps %5, %5\n\tvsqrtps %6, %6\n\tvsqrtps %7, %7"
          : "+x"(a0), "+x"(a1), "+x"(a2), "+x"(a3), "+x"(a4), "+x"(a5), "+x"(a6), "+x"(a7));
    else
      asm volatile(
          "vdivps %8, %0, %0\n\tvdivps %8, %1, %1\n\tvdivps %8, %2, %2\n\tvdivps %8, %3, %3\n\t"
          "vdivps %8, %4, %4\n\tvdivps %8, %5, %5\n\tvdivps %8, %6, %6\n\tvdivps %8, %7, %7"
          : "+x"(a0), "+x"(a1), "+x"(a2), "+x"(a3), "+x"(a4), "+x"(a5), "+x"(a6), "+x"(a7)
          : "x"(d));
  }
  return (threadSeconds() - t0) * clockMHz * 1e6 / (8.0 * n);
}

__attribute__((target("avx2"))) void addPass() {
  for (int i = 0; i < kLanes; i += 8)
    _mm256_store_ps(regD + i, _mm256_add_ps(_mm256_load_ps(regA + i), _mm256_load_ps(regB + i)));
}
__attribute__((target("avx2"))) void divPass() {
  for (int i = 0; i < kLanes; i += 8)
    _mm256_store_ps(regD + i, _mm256_div_ps(_mm256_load_ps(regA + i), _mm256_load_ps(regB + i)));
}
__attribute__((target("avx2"))) void sqrtPass() {
  for (int i = 0; i < kLanes; i += 8)
    _mm256_store_ps(regD + i, _mm256_sqrt_ps(_mm256_load_ps(regA + i)));
}

}  // namespace

MachineCeiling measureMachineCeiling(double clockMHz) {
  MachineCeiling c;
  if (!__builtin_cpu_supports("avx2")) return c;  // lanes = 0: not measured
  c.lanes = 8;
  c.registerAddLaneOps = registerAdds(clockMHz);
  c.registerDivCycles = registerDivider(clockMHz, false);
  c.registerSqrtCycles = registerDivider(clockMHz, true);
  c.memoryAddCycles = cyclesPerVector(addPass, clockMHz, kLanes / 8);
  c.memoryDivCycles = cyclesPerVector(divPass, clockMHz, kLanes / 8);
  c.memorySqrtCycles = cyclesPerVector(sqrtPass, clockMHz, kLanes / 8);
  return c;
}

}  // namespace frep::bench
