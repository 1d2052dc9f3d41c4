// hfLib SARDF set operations hfDUni/hfDInt/hfDSub (Fayolle et al., signed approximate
// real distance functions; sardf.c + quartic.c in the original). Not expanded yet: a call
// is a compile error naming the function.
#include "hfc/lib/lib_util.h"

namespace hfc::lib {
namespace {
HF_LIB_FN(dUni, "hfDUni") { return notImplemented(k); }
HF_LIB_FN(dInt, "hfDInt") { return notImplemented(k); }
HF_LIB_FN(dSub, "hfDSub") { return notImplemented(k); }
}  // namespace

void addSardf(Table& t) {
  t.push_back({"hfduni", {R, R, R, R}, dUni});
  t.push_back({"hfdint", {R, R, R, R}, dInt});
  t.push_back({"hfdsub", {R, R, R, R}, dSub});
}

}  // namespace hfc::lib
