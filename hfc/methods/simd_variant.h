// Which instruction set a packet kernel of hfc_methods (the span walk, the analytic packet)
// runs: the widest this processor has, or the one an environment variable names, where the
// processor has it (tests run every variant that way).
#pragma once

namespace hfc {

enum class SimdLevel { Avx512, Avx2, Generic };

// envVar: e.g. "FREP_WALK_ISA"; its value avx512|avx2|generic asks for a variant (avx512 on a
// processor without it gives avx2 where there is avx2).
SimdLevel chooseSimdLevel(const char* envVar);
const char* simdLevelName(SimdLevel level);

}  // namespace hfc
