// The tape interpreter's entry points, one per ISA (run_avx512.cpp, run_avx2.cpp,
// run_generic.cpp compile run_kernels.h with their own flags), and the run-time choice.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hfc/batch/tape.h"

namespace hfc::batch {

// Lanes per register: a chunk of points evaluated together by each tape instruction. Chosen
// per call (chooseChunk): no wider than the call's n needs, and narrow enough that the
// registers stay in L1/L2. Each size is a separate instantiation of the interpreter.
constexpr int kChunkSizes[] = {16, 64, 128, 256, 512};
constexpr int kMaxChunk = 512;
int chooseChunk(int n, const Tape& t);  // FREP_BATCH_CHUNK=N forces one of kChunkSizes
void forceChunk(int chunk);             // the same from code (benchmarks); 0 = automatic

struct RunArgs {
  const float* in[3] = {nullptr, nullptr, nullptr};  // x, y, z (null: 0)
  float* const* outs = nullptr;                      // one array per tape output (null: skip)
  int n = 0;
  int chunk = 128;           // one of kChunkSizes
  float* regs = nullptr;     // tape.regCount * chunk floats, 64-byte aligned
  int32_t* masks = nullptr;  // 2 * (tape.maxDepth + 1) * chunk, 64-byte aligned
  bool capHit = false;       // set when some loop stopped at its cap
};

using RunFn = void (*)(const Tape&, RunArgs&);

namespace avx512 {
void runTape(const Tape& t, RunArgs& a);
}
namespace avx2 {
void runTape(const Tape& t, RunArgs& a);
}
namespace generic {
void runTape(const Tape& t, RunArgs& a);
}

// The widest variant this CPU supports (cpuid), or the one named by FREP_BATCH_ISA
// ("avx512", "avx2", "generic") when set.
RunFn selectRunner();
const char* selectedIsaName();

}  // namespace hfc::batch
