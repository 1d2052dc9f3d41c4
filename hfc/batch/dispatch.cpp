// Run-time choice of the interpreter variant (chooseSimdLevel), with
// FREP_BATCH_ISA=avx512|avx2|generic to force one (for tests and benchmarks).
#include <atomic>
#include <cstdlib>

#include "hfc/batch/run_tape.h"
#include "hfc/batch/simd_variant.h"

namespace hfc::batch {

namespace {
struct Choice {
  RunFn fn;
  const char* name;
};

Choice choose() {
  switch (chooseSimdLevel("FREP_BATCH_ISA")) {
    case SimdLevel::Avx512: return {avx512::runTape, "avx512"};
    case SimdLevel::Avx2: return {avx2::runTape, "avx2"};
    case SimdLevel::Generic: break;
  }
  return {generic::runTape, "generic"};
}

const Choice& choice() {
  static const Choice c = choose();
  return c;
}
}  // namespace

namespace {
int validChunk(int c) {
  for (int k : kChunkSizes)
    if (k == c) return c;
  return 0;
}
std::atomic<int> forcedChunk{[] {
  const char* e = std::getenv("FREP_BATCH_CHUNK");
  return validChunk(e ? std::atoi(e) : 0);
}()};
}  // namespace

void forceChunk(int c) { forcedChunk = validChunk(c); }

int chooseChunk(int n, const Tape& t) {
  if (int f = forcedChunk.load(std::memory_order_relaxed)) return f;
  // Registers within about 32 KiB (the L1 data cache is 48 KiB): wider chunks spread the
  // dispatch of each instruction over more lanes, but past L1 the loads and stores slow down.
  int maxc = 16;
  for (int c : kChunkSizes)
    if (static_cast<long>(t.regCount) * c * 4 <= 32 * 1024) maxc = c;
  int want = kMaxChunk;
  for (int c : kChunkSizes)
    if (c >= n) {
      want = c;
      break;
    }
  return want < maxc ? want : maxc;
}

RunFn selectRunner() { return choice().fn; }
const char* selectedIsaName() { return choice().name; }

}  // namespace hfc::batch
