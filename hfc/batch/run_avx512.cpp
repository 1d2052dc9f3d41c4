// The tape interpreter built for avx512 (flags set in CMakeLists.txt).
#define BATCH_ISA avx512
#include "hfc/batch/run_kernels.h"
