// The function table: every callable name of the original functions_info[] is present with
// its exact arity and argument kinds, names are lower case, and the built-ins compute what
// the reference computes (sign() = 1, mod = fmod of rounded args, strict errors).
#include <cctype>
#include <cmath>
#include <set>

#include "lib_harness.h"

namespace hfc::test {
namespace {

struct Row {
  const char* name;
  const char* kinds;  // 'r' real, 'a' array
};

// functions_info[] of hfp 2.x (int_global.c), lower-cased.
const Row kRows[] = {
    {"sqrt", "r"},
    {"exp", "r"},
    {"log", "r"},
    {"logd", "r"},
    {"sin", "r"},
    {"cos", "r"},
    {"tan", "r"},
    {"asin", "r"},
    {"acos", "r"},
    {"atan", "r"},
    {"abs", "r"},
    {"sinh", "r"},
    {"cosh", "r"},
    {"tanh", "r"},
    {"sign", "r"},
    {"mod", "rr"},
    {"max", "rr"},
    {"min", "rr"},
    {"atan2", "rr"},
    {"ceil", "r"},
    {"floor", "r"},
    {"int", "r"},
    {"frac", "r"},
    {"hfsphere", "aar"},
    {"hfellipsoid", "aarrr"},
    {"hftorusz", "aarr"},
    {"hftorusx", "aarr"},
    {"hftorusy", "aarr"},
    {"hfellcylx", "aarr"},
    {"hfellcyly", "aarr"},
    {"hfellcylz", "aarr"},
    {"hfcylinderx", "aar"},
    {"hfcylindery", "aar"},
    {"hfcylinderz", "aar"},
    {"hfblock", "aarrr"},
    {"hfblobby", "aaaaaar"},
    {"hfmetaball", "aaaaaar"},
    {"hfsoft", "aaaaar"},
    {"hfscale3d", "arrr"},
    {"hfshift3d", "arrr"},
    {"hfrotate3dz", "ar"},
    {"hfrotate3dy", "ar"},
    {"hfrotate3dx", "ar"},
    {"hfblenduni", "rrrrr"},
    {"hfblendint", "rrrrr"},
    {"hftwistz", "arrrr"},
    {"hftwisty", "arrrr"},
    {"hftwistx", "arrrr"},
    {"hfstretch3d", "aarrr"},
    {"hftaperz", "arrrr"},
    {"hftapery", "arrrr"},
    {"hftaperx", "arrrr"},
    {"hfconvpoint", "aaar"},
    {"hfconvline", "aaaar"},
    {"hfconvarc", "aaaaaaar"},
    {"hfconvtriangle", "aaar"},
    {"hfbeziervolume", "arrraa"},
    {"hfconvliner", "aaar"},
    {"hfconvcurve", "aaar"},
    {"hfconvmesh", "aaaar"},
    {"hfnoiseg", "arrr"},
    {"hfsuperell", "aarrrrr"},
    {"hfconex", "aar"},
    {"hfconey", "aar"},
    {"hfconez", "aar"},
    {"hfellconex", "aarr"},
    {"hfellconey", "aarr"},
    {"hfellconez", "aarr"},
    {"hfspacemapcubic", "aaaa"},
    {"hfspacemapexp", "aaaa"},
    {"hfa_wave", "rrrr"},
    {"hfa_checkerboard", "aaaaaa"},
    {"hfa_union", "rraaar"},
    {"hfa_crackles", "aaraa"},
    {"hfa_circles", "aaaa"},
    {"hfa_noiseg", "arr"},
    {"hfa_noisep", "a"},
    {"hfa_turbulence", "ar"},
    {"hfa_setcolor", "rarrr"},
    {"hfa_setattributes", "raa"},
    {"hfa_lerp", "aaarrr"},
    {"hfa_cerp", "aaarrr"},
    {"hfa_clamp", "rrr"},
    {"hfa_floor", "r"},
    {"hfa_pulse", "rrr"},
    {"hfa_lookuptable", "raaa"},
    {"hfa_smoothlookuptable", "raaa"},
    {"hfa_step", "rr"},
    {"hfa_smoothstep", "rrrrrr"},
    {"hfa_modulo", "rr"},
    {"hfa_spline", "aarrr"},
    {"hfa_rgbtohsv", "aa"},
    {"hfa_hsvtorgb", "aa"},
    {"hfdconex", "aar"},
    {"hfdconey", "aar"},
    {"hfdconez", "aar"},
    {"hfdcylinder", "aaar"},
    {"hfdellipsoid", "aarrr"},
    {"hfdtorusx", "aarr"},
    {"hfdtorusy", "aarr"},
    {"hfdtorusz", "aarr"},
    {"hfduni", "rrrr"},
    {"hfdint", "rrrr"},
    {"hfdsub", "rrrr"},
    {"hfdblenduni", "rrr"},
    {"hfdblendint", "rrr"},
    {"hfsawtooth", "rrrr"},
};

TEST(LibTable, EveryCallableFunctionWithItsArity) {
  for (const Row& r : kRows) {
    const LibFunction* f = findLibFunction(r.name);
    ASSERT_NE(f, nullptr) << r.name;
    std::string want;
    for (const char* c = r.kinds; *c; ++c) want += *c;
    std::string got;
    for (ArgKind k : f->params) got += k == ArgKind::Real ? 'r' : 'a';
    EXPECT_EQ(got, want) << r.name;
  }
  EXPECT_EQ(libFunctions().size(), sizeof(kRows) / sizeof(kRows[0]));
}

TEST(LibTable, NamesAreLowerCaseAndUnique) {
  std::set<std::string> seen;
  for (const LibFunction& f : libFunctions()) {
    for (const char* c = f.name; *c; ++c)
      EXPECT_FALSE(std::isupper(static_cast<unsigned char>(*c))) << f.name;
    EXPECT_TRUE(seen.insert(f.name).second) << f.name;
  }
  EXPECT_EQ(findLibFunction("hfnosuch"), nullptr);
  EXPECT_EQ(findLibFunction("HFSPHERE"), nullptr);  // callers pass lower-cased names
}

double builtin(const char* name, std::vector<double> v) {
  LibCall c;
  for (double d : v) c.real(d);
  return valueAt(c.build(name), {0, 0, 0});
}

TEST(LibBuiltins, ReferenceSemantics) {
  EXPECT_EQ(builtin("sign", {-3}), 1.0);
  EXPECT_EQ(builtin("sign", {0}), 1.0);
  EXPECT_EQ(builtin("mod", {7.6, 3}), 2.0);
  EXPECT_EQ(builtin("mod", {-7, 3}), -1.0);
  EXPECT_TRUE(std::isnan(builtin("mod", {7, 0})));
  EXPECT_EQ(builtin("int", {-2.7}), -2.0);
  EXPECT_DOUBLE_EQ(builtin("frac", {-2.75}), -0.75);
  EXPECT_EQ(builtin("ceil", {1.2}), 2.0);
  EXPECT_EQ(builtin("floor", {-1.2}), -2.0);
  EXPECT_DOUBLE_EQ(builtin("logd", {1000}), 3.0);
  EXPECT_DOUBLE_EQ(builtin("atan2", {1, -1}), std::atan2(1.0, -1.0));
  EXPECT_EQ(builtin("max", {2, 5}), 5.0);
  EXPECT_EQ(builtin("min", {2, 5}), 2.0);
  Rng r;
  for (int i = 0; i < 50; ++i) {
    double v = r.uni(-0.99, 0.99);
    EXPECT_TRUE(near(builtin("sqrt", {v + 1}), std::sqrt(v + 1)));
    EXPECT_TRUE(near(builtin("exp", {v}), std::exp(v)));
    EXPECT_TRUE(near(builtin("log", {v + 1}), std::log(v + 1)));
    EXPECT_TRUE(near(builtin("sin", {v}), std::sin(v)));
    EXPECT_TRUE(near(builtin("cos", {v}), std::cos(v)));
    EXPECT_TRUE(near(builtin("tan", {v}), std::tan(v)));
    EXPECT_TRUE(near(builtin("asin", {v}), std::asin(v)));
    EXPECT_TRUE(near(builtin("acos", {v}), std::acos(v)));
    EXPECT_TRUE(near(builtin("atan", {v}), std::atan(v)));
    EXPECT_TRUE(near(builtin("abs", {v}), std::fabs(v)));
    EXPECT_TRUE(near(builtin("sinh", {v}), std::sinh(v)));
    EXPECT_TRUE(near(builtin("cosh", {v}), std::cosh(v)));
    EXPECT_TRUE(near(builtin("tanh", {v}), std::tanh(v)));
  }
}

PointResult builtinResult(const char* name, double v) {
  LibCall c;
  c.real(v);
  return evalAt(c.build(name), {0, 0, 0});
}

TEST(LibBuiltins, StrictErrors) {
  EXPECT_EQ(builtinResult("sqrt", -1).status, EvalStatus::DomainError);
  EXPECT_EQ(builtinResult("log", 0).status, EvalStatus::DomainError);
  EXPECT_EQ(builtinResult("logd", -2).status, EvalStatus::DomainError);
  EXPECT_EQ(builtinResult("asin", 1.5).status, EvalStatus::DomainError);
  EXPECT_EQ(builtinResult("acos", -1.5).status, EvalStatus::DomainError);
  EXPECT_EQ(builtinResult("tan", M_PI / 2).status, EvalStatus::DomainError);
}

}  // namespace
}  // namespace hfc::test
