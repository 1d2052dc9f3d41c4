// hfLib Perlin noise attributes hfA_NoiseP / hfA_Turbulence. The original fills its tables
// with srand(time(NULL)) (different every run); frep will use a fixed, documented seed.
// Not expanded yet: a call is a compile error naming the function.
#include "hfc/lib/lib_util.h"

namespace hfc::lib {
namespace {
HF_LIB_FN(noiseP, "hfA_NoiseP") { return notImplemented(k); }
HF_LIB_FN(turbulence, "hfA_Turbulence") { return notImplemented(k); }
}  // namespace

void addPerlin(Table& t) {
  t.push_back({"hfa_noisep", {A}, noiseP});
  t.push_back({"hfa_turbulence", {A, R}, turbulence});
}

}  // namespace hfc::lib
