// hfLib procedural colour maps and colour-space helpers: hfA_CheckerBoard, hfA_Circles,
// hfA_Crackles, hfA_LookUpTable, hfA_SmoothLookUpTable, hfA_Spline, hfA_RGBToHSV,
// hfA_HSVToRGB. Not expanded yet: a call is a compile error naming the function.
#include "hfc/lib/lib_util.h"

namespace hfc::lib {
namespace {
HF_LIB_FN(checker, "hfA_CheckerBoard") { return notImplemented(k); }
HF_LIB_FN(circles, "hfA_Circles") { return notImplemented(k); }
HF_LIB_FN(crackles, "hfA_Crackles") { return notImplemented(k); }
HF_LIB_FN(lookUp, "hfA_LookUpTable") { return notImplemented(k); }
HF_LIB_FN(smoothLookUp, "hfA_SmoothLookUpTable") { return notImplemented(k); }
HF_LIB_FN(spline, "hfA_Spline") { return notImplemented(k); }
HF_LIB_FN(rgbToHsv, "hfA_RGBToHSV") { return notImplemented(k); }
HF_LIB_FN(hsvToRgb, "hfA_HSVToRGB") { return notImplemented(k); }
}  // namespace

void addColourMaps(Table& t) {
  t.push_back({"hfa_checkerboard", {A, A, A, A, A, A}, checker});
  t.push_back({"hfa_circles", {A, A, A, A}, circles});
  t.push_back({"hfa_crackles", {A, A, R, A, A}, crackles});
  t.push_back({"hfa_lookuptable", {R, A, A, A}, lookUp});
  t.push_back({"hfa_smoothlookuptable", {R, A, A, A}, smoothLookUp});
  t.push_back({"hfa_spline", {A, A, R, R, R}, spline});
  t.push_back({"hfa_rgbtohsv", {A, A}, rgbToHsv});
  t.push_back({"hfa_hsvtorgb", {A, A}, hsvToRgb});
}

}  // namespace hfc::lib
