// The tape interpreter built for avx2 (flags set in CMakeLists.txt).
#define BATCH_ISA avx2
#include "hfc/batch/run_kernels.h"
