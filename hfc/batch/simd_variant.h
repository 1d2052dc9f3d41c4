// Which instruction-set variant a vector kernel runs (the batch evaluator's interpreter, the
// span walk, the analytic packet): the widest this processor has, or the one an environment
// variable names, where the processor has it (tests run every variant that way).
#pragma once

namespace hfc {

enum class SimdLevel { Avx512, Avx2, Generic };

// envVar: e.g. "FREP_WALK_ISA"; its value avx512|avx2|generic asks for a variant (avx512 on a
// processor without it gives avx2 where there is avx2; another value asks for nothing).
SimdLevel chooseSimdLevel(const char* envVar);
const char* simdLevelName(SimdLevel level);

}  // namespace hfc
