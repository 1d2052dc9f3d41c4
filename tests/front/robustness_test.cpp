// Robustness: a bounded run of randomly mutated models (tokens deleted, duplicated, swapped,
// replaced; lines cut; bytes inserted) through the whole compiler. Each must come back with
// ok or with diagnostics, never crash or hang; a model that compiles must verify and
// evaluate. Sources: the conformance models (when ../shared is present) and the samples here.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"

using namespace hfc;

namespace {

const char* kSamples[] = {
    R"(-- sample: CSG with calls
Parallelepiped(x[3], a[6]) {
Parallelepiped = (x[1] - a[1]) & (-(x[1] - a[1]) + a[4]) & (x[2] - a[2]) & (-(x[2] - a[2]) + a[5] &
(x[3] - a[3]) & (-(x[3] - a[3]) + a[6]));
}
Sphere(x[3], a[1]) { Sphere = a[1]^2 - x[1]^2 - x[2]^2 - x[3]^2; }
CSGobj(x[3], a[1]) {
array param[6], rad[1];
param = [-9.0, -8., -9, 18.0, 16., 18];
rad[1] = 10.;
block = Parallelepiped(x, param);
CSGobj = block \ Sphere(x,rad);
}
)",
    R"(my_model(x[3], a[1], s[3])
{
  array x0[3], y0[3], z0[3], d[3], c[3], xt[3];
  x0 = [2., 1.4, -1.4]; y0 = [8, 8, 8]; z0 = [0, -1.4, -1.4]; d = [2.5, 2.5, 2.7];
  c = [0, -9, 0];
  xt[1] = x[1]; xt[2] = x[2]; xt[3] = x[3];
  r = hfRotate3DZ(xt, 0.5);
  torus = hfTorusY(xt, c, 3.5, 1);
  sum = 0.; i = 1;
  while (i < 4) loop
    dx = x[1] - x0[i]; dy = x[2] - y0[i]; dz = x[3] - z0[i];
    r = sqrt(dx*dx + dy*dy + dz*dz);
    if (r <= d[i]) then sum = sum + (1 - r/d[i])^2; else sum = sum - 0.01; endif;
    i = i + 1;
  endloop;
  if not sum > 1 and torus > 0 or x[1] = 0 then s[1] = 1; s = [0.5, 0.25, 1]; endif;
  my_model = (1 - (x[1]/0.8)^4 - (x[2]/10)^4) | torus | sum - 0.2 @ ~x[3] + -x[2]^2;
}
)",
    R"(my_model(x[4], a[2]) { v = 0; if x[4] > 0 then v = a[1] / x[4]; endif; w = mod(x[1], 3) + atan2(x[2], x[3]);
 my_model = v + w + logd(abs(x[1]) + 1) + 2^3^2 - tan(x[2]) + hfBlendUni(x[1], x[2], 0.5, 1, 1); })",
};

std::vector<std::string> corpus() {
  std::vector<std::string> c(std::begin(kSamples), std::end(kSamples));
  std::filesystem::path dir = std::filesystem::path(FREP_SHARED_DIR) / "conformance" / "cases";
  std::error_code ec;
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".hf") names.push_back(e.path().string());
  std::sort(names.begin(), names.end());
  for (const std::string& n : names) {
    std::ifstream in(n, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    if (ss.str().size() < 20000)
      c.push_back(ss.str());  // the big generated ones add time, not shapes
  }
  return c;
}

// Crude lexeme split: runs of name characters, runs of digits/dots, single other characters.
std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  size_t i = 0;
  auto word = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
  };
  while (i < s.size()) {
    size_t j = i + 1;
    if (word(s[i]))
      while (j < s.size() && word(s[j])) ++j;
    out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

std::string mutate(const std::string& src, std::mt19937& rng) {
  std::vector<std::string> t = split(src);
  static const char* kInsert[] = {
      "(",     ")",   "[",        "]",    "{",          "}",     ";",     ",",    "=",
      "-",     "--",  "^",        "if",   "then",       "endif", "while", "loop", "endloop",
      "array", "x",   "a",        "s",    "1e05",       "007",   "\r",    "\"",   "my_model",
      "not",   "xor", "hfSphere", "sqrt", "9999999999", "\t"};
  int n = 1 + static_cast<int>(rng() % 4);
  for (int k = 0; k < n && !t.empty(); ++k) {
    size_t i = rng() % t.size(), j = rng() % t.size();
    switch (rng() % 6) {
      case 0: t.erase(t.begin() + static_cast<long>(i)); break;
      case 1: t.insert(t.begin() + static_cast<long>(i), t[i]); break;
      case 2: std::swap(t[i], t[j]); break;
      case 3: t[i] = kInsert[rng() % (sizeof kInsert / sizeof kInsert[0])]; break;
      case 4:
        t.insert(t.begin() + static_cast<long>(i), std::string(1, static_cast<char>(rng() % 256)));
        break;
      case 5: t.resize(i + 1); break;  // truncation
    }
  }
  std::string out;
  for (const std::string& s : t) out += s;
  return out;
}

}  // namespace

TEST(Robustness, MutatedModelsNeverCrashTheCompiler) {
  std::vector<std::string> c = corpus();
  unsigned seed = 12345;
  if (const char* e = std::getenv("HFC_ROBUSTNESS_SEED"))
    seed = static_cast<unsigned>(std::atoi(e));
  std::mt19937 rng(seed);
  int accepted = 0, rejected = 0;
  CompileOptions opts;
  opts.loopCap = 100;
  int iterations = 3000;  // HFC_ROBUSTNESS_ITERATIONS overrides, for longer local runs
  if (const char* e = std::getenv("HFC_ROBUSTNESS_ITERATIONS"))
    iterations = std::max(1, std::atoi(e));
  for (int iter = 0; iter < iterations; ++iter) {
    const std::string& base = c[static_cast<size_t>(iter) % c.size()];
    std::string text = mutate(base, rng);
    CompiledModel m = compileSource(text, "mutant.hf", opts);
    if (m.ok) {
      ++accepted;
      ASSERT_EQ(verifyProgram(m.program), "") << text;
      PointEvaluator ev(m.program);
      std::vector<double> x(std::max(1, m.program.xDim), 0.25), a(std::max(1, m.program.aDim), 0.5);
      PointResult r = ev.eval(x, a);
      (void)r;
    } else {
      ++rejected;
      bool hasError = false;
      for (const Diagnostic& d : m.diagnostics) {
        hasError |= d.severity == Diagnostic::Severity::Error;
        EXPECT_FALSE(formatDiagnostic(d).empty());
      }
      ASSERT_TRUE(hasError) << "rejected without an error message:\n" << text;
    }
  }
  EXPECT_GT(rejected, 100);
  EXPECT_GT(accepted, 10);
}

TEST(Robustness, HostileInputs) {
  std::vector<std::string> inputs = {
      "",
      std::string(1, '\0'),
      std::string(100000, '('),
      std::string(100000, '-'),
      std::string(50000, '{'),
      "my_model(x[3], a[1]) { my_model = " + std::string(50000, '~') + "1; }",
      "my_model(x[3], a[1]) {" + std::string(100000, ';') + "}",
      "my_model(x[3], a[1]) { array c[99999]; my_model = c[99999]; }",
      "my_model(x[3], a[1]) { while 1 loop endloop; my_model = 1; }",
      "\xff\xfe\x00\x01 garbage \x80\x81",
  };
  std::string chain = "my_model(x[3], a[1]) { my_model = x[1]";
  for (int i = 0; i < 100000; ++i) chain += i % 2 ? " | x[2]" : " + x[3]";
  inputs.push_back(chain + "; }");
  std::string cond = "my_model(x[3], a[1]) { v = 0; if x[1] > 0";
  for (int i = 0; i < 20000; ++i) cond += " and x[2] < 1";
  inputs.push_back(cond + " then v = 1; endif; my_model = v; }");
  std::string many;
  for (int i = 0; i < 3000; ++i) {
    std::string n = std::to_string(i);
    many.append("o").append(n).append("(x[3], a[1]) { o").append(n).append(" = 1; }\n");
  }
  inputs.push_back(many);
  for (const std::string& t : inputs) {
    CompiledModel m = compileSource(t, "hostile.hf");
    if (m.ok) {
      EXPECT_EQ(verifyProgram(m.program), "");
    }
  }
}
