// The tape interpreter's entry points, one per ISA (run_avx512.cpp, run_avx2.cpp,
// run_generic.cpp compile run_kernels.h with their own flags), and the run-time choice.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hfc/batch/tape.h"

namespace hfc::batch {

// Lanes per register: a chunk of points evaluated together by each tape instruction.
constexpr int kChunk = 128;

struct RunArgs {
  const float* in[3] = {nullptr, nullptr, nullptr};  // x, y, z (null: 0)
  float* const* outs = nullptr;                      // one array per tape output (null: skip)
  int n = 0;
  float* regs = nullptr;     // tape.regCount * kChunk floats, 64-byte aligned
  int32_t* masks = nullptr;  // 2 * (tape.maxDepth + 1) * kChunk, 64-byte aligned
  bool capHit = false;       // set when some loop stopped at its cap
};

using RunFn = void (*)(const Tape&, RunArgs&);

namespace avx512 { void runTape(const Tape& t, RunArgs& a); }
namespace avx2 { void runTape(const Tape& t, RunArgs& a); }
namespace generic { void runTape(const Tape& t, RunArgs& a); }

// The widest variant this CPU supports (cpuid), or the one named by FREP_BATCH_ISA
// ("avx512", "avx2", "generic") when set.
RunFn selectRunner();
const char* selectedIsaName();

}  // namespace hfc::batch
