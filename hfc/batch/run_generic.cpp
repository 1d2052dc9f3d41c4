// The tape interpreter built for generic (flags set in CMakeLists.txt).
#define BATCH_ISA generic
#include "hfc/batch/run_kernels.h"
