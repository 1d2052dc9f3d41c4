// hfLib convolution arcs, triangles and meshes (hfConvArc.c, hfConvTriangle.c,
// hfConvMesh.c). Not expanded yet: a call is a compile error naming the function.
#include "hfc/lib/lib_util.h"

namespace hfc::lib {
namespace {
HF_LIB_FN(convArc, "hfConvArc") { return notImplemented(k); }
HF_LIB_FN(convTriangle, "hfConvTriangle") { return notImplemented(k); }
HF_LIB_FN(convMesh, "hfConvMesh") { return notImplemented(k); }
}  // namespace

void addConvolutionShapes(Table& t) {
  t.push_back({"hfconvarc", {A, A, A, A, A, A, A, R}, convArc});
  t.push_back({"hfconvtriangle", {A, A, A, R}, convTriangle});
  t.push_back({"hfconvmesh", {A, A, A, A, R}, convMesh});
}

}  // namespace hfc::lib
