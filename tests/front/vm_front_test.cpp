// The .vm front end: lowering (negated SDF, the slab of a 2-D model), file:line:col errors
// through compileFile, and the peer benchmark models of ../shared with the op counts their
// README states.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"
#include "hfc/front/vm_parser.h"

namespace {

namespace fs = std::filesystem;

std::string writeTemp(const std::string& name, const std::string& text) {
  fs::path p = fs::temp_directory_path() / ("frep_vm_test_" + name);
  std::ofstream(p) << text;
  return p.string();
}

double valueAt(const hfc::Program& p, double x, double y, double z) {
  hfc::PointEvaluator ev(p);
  const double pt[3] = {x, y, z};
  const double a[1] = {0};
  return ev.eval(pt, a).value;
}

// A sphere of radius 1 in the SDF convention: sqrt(x^2 + y^2 + z^2) - 1.
const char* kSphere =
    "# unit sphere\n"
    "_0 var-x\n_1 var-y\n_2 var-z\n"
    "_3 square _0\n_4 square _1\n_5 square _2\n"
    "_6 add _3 _4\n_7 add _6 _5\n_8 sqrt _7\n_9 const 1\n_a sub _8 _9\n";

TEST(VmFront, SphereIsNegatedIntoHyperFunSigns) {
  const std::string path = writeTemp("sphere.vm", kSphere);
  hfc::CompiledModel m = hfc::compileFile(path);
  ASSERT_TRUE(m.ok);
  EXPECT_EQ(m.program.objectName, "frep_vm_test_sphere");
  EXPECT_NEAR(valueAt(m.program, 0, 0, 0), 1.0, 1e-12);   // inside: positive
  EXPECT_NEAR(valueAt(m.program, 2, 0, 0), -1.0, 1e-12);  // outside: negative
  EXPECT_NEAR(valueAt(m.program, 0, 0, 0.5), 0.5, 1e-12);
  fs::remove(path);
}

TEST(VmFront, TwoDModelIsIntersectedWithAThinSlab) {
  hfc::CompiledModel m = hfc::compileSource(
      "_0 var-x\n_1 var-y\n_2 square _0\n_3 square _1\n_4 add _2 _3\n_5 sqrt _4\n"
      "_6 const 0.5\n_7 sub _5 _6\n",
      "disc.vm");
  ASSERT_TRUE(m.ok);
  hfc::VmOptions defaults;
  const double h = defaults.slabHalfThickness;
  EXPECT_GT(valueAt(m.program, 0.1, 0.1, 0), 0);       // in the disc, in the slab
  EXPECT_LT(valueAt(m.program, 0.1, 0.1, 2 * h), 0);   // in the disc, above the slab
  EXPECT_LT(valueAt(m.program, 0.8, 0.0, 0), 0);       // outside the disc
  EXPECT_NEAR(valueAt(m.program, 0, 0, 0), h, 1e-12);  // min(0.5, h - |z|)
}

TEST(VmFront, BadInputReportsFileLineColumn) {
  const std::string path = writeTemp("bad.vm", "_0 var-x\n_1 cube _0\n_2 add _0 _7\n_0 neg _0\n");
  hfc::CompiledModel m = hfc::compileFile(path);
  EXPECT_FALSE(m.ok);
  ASSERT_EQ(m.diagnostics.size(), 3u);
  EXPECT_EQ(m.diagnostics[0].loc.line, 2);
  EXPECT_EQ(m.diagnostics[0].loc.col, 4);
  EXPECT_NE(m.diagnostics[0].message.find("unknown opcode 'cube'"), std::string::npos);
  EXPECT_EQ(m.diagnostics[1].loc.line, 3);
  EXPECT_EQ(m.diagnostics[1].loc.col, 11);
  EXPECT_NE(m.diagnostics[1].message.find("'_7'"), std::string::npos);
  EXPECT_EQ(m.diagnostics[2].loc.line, 4);
  EXPECT_NE(m.diagnostics[2].message.find("defined twice"), std::string::npos);
  const std::string text = hfc::formatDiagnostic(m.diagnostics[0]);
  EXPECT_EQ(text.rfind(path + ":2:4: error:", 0), 0u) << text;
  fs::remove(path);
}

TEST(VmFront, OperandCountAndNumbersAreChecked) {
  hfc::CompiledModel m = hfc::compileSource("_0 var-x _1\n_1 const abc\n_2 add _0\n", "b.vm");
  EXPECT_FALSE(m.ok);
  ASSERT_EQ(m.diagnostics.size(), 3u);
  EXPECT_EQ(m.diagnostics[0].loc.col, 10);
  EXPECT_NE(m.diagnostics[1].message.find("expected a number"), std::string::npos);
  EXPECT_NE(m.diagnostics[2].message.find("takes 2 operand(s), found 1"), std::string::npos);
  EXPECT_FALSE(hfc::compileSource("# nothing\n", "empty.vm").ok);
}

// The peer models: they load, and their op counts are the README's (prospero 7,866 exactly,
// bear about 655, colonnade about 805).
TEST(VmFront, PeerModelsLoadWithTheirOpCounts) {
  const fs::path dir = fs::path(FREP_SHARED_DIR) / "peer-models";
  if (!fs::exists(dir)) GTEST_SKIP() << "no ../shared/peer-models";
  struct Case {
    const char* file;
    int ops;
    int slack;
    bool twoD;
  };
  for (const Case& c : {Case{"prospero.vm", 7866, 0, true}, Case{"bear.vm", 655, 8, false},
                        Case{"colonnade.vm", 805, 8, false}}) {
    std::ifstream in(dir / c.file);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    hfc::SourceText src(text, c.file);
    hfc::DiagSink diags(src);
    hfc::Program p;
    hfc::VmInfo info;
    ASSERT_TRUE(hfc::lowerVm(src, diags, p, &info)) << c.file;
    EXPECT_NEAR(info.ops, c.ops, c.slack) << c.file;
    EXPECT_EQ(info.twoD, c.twoD) << c.file;
    hfc::CompiledModel m = hfc::compileFile((dir / c.file).string());
    EXPECT_TRUE(m.ok) << c.file;
    EXPECT_TRUE(std::isfinite(valueAt(m.program, 0.1, 0.2, 0.0))) << c.file;
  }
}

}  // namespace
