// The hfc command: compile a HyperFun model, dump its stages, evaluate it at a point, or run
// a conformance directory. Exit codes: 0 ok, 1 compile error / failures, 2 domain error at
// --eval, 64 usage error (docs/hfc.md).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "hfc/cli/conformance.h"
#include "hfc/cli/options.h"
#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"
#include "hfc/glsl/glsl_emitter.h"
#include "hfc/lower/front_end.h"

namespace {

void printDiagnostics(const std::vector<hfc::Diagnostic>& ds) {
  for (const hfc::Diagnostic& d : ds) std::cerr << hfc::formatDiagnostic(d);
}

// `hfc conform DIR`: 0 when every case passed (and there was one), else 1.
int runConform(const std::string& dir) {
  hfc::ConformanceSummary s = hfc::runConformance(dir, std::cout);
  return (s.failed == 0 && s.passed > 0) ? 0 : 1;
}

// --dump tokens|ast: the front end alone, over every object of the file.
int dumpFrontEnd(const std::string& model, hfc::Dump dump) {
  std::string text, error;
  if (!hfc::readFileText(model, &text, &error)) {
    std::cerr << "hfc: " << error << "\n";
    return 1;
  }
  hfc::FrontEndResult fe = hfc::runFrontEnd(text, model);
  std::cout << (dump == hfc::Dump::Tokens ? hfc::dumpTokens(fe.tokens) : hfc::dumpAst(fe.module));
  printDiagnostics(fe.diags->diagnostics());
  return fe.diags->hasErrors() ? 1 : 0;
}

// The selected object's optimised IR, or nothing after printing the diagnostics and the
// error count.
std::optional<hfc::Program> compileModel(const std::string& model,
                                         const hfc::CompileOptions& opts) {
  hfc::CompiledModel m = hfc::compileFile(model, opts);
  printDiagnostics(m.diagnostics);
  if (!m.ok) {
    int errors = 0;
    for (const hfc::Diagnostic& d : m.diagnostics)
      errors += d.severity == hfc::Diagnostic::Severity::Error;
    std::cerr << model << ": " << errors << " error" << (errors == 1 ? "" : "s") << "\n";
    return std::nullopt;
  }
  return std::move(m.program);
}

// --dump ir|glsl, or (with neither --dump nor --eval) the one-line summary of the object.
void dumpProgram(const hfc::Program& p, hfc::Dump dump, bool evaluating) {
  if (dump == hfc::Dump::Ir) std::cout << hfc::printProgram(p);
  if (dump == hfc::Dump::Glsl) std::cout << hfc::emitGlsl(p).code;
  if (dump == hfc::Dump::None && !evaluating)
    std::cout << "object " << p.objectName << " x[" << p.xDim << "] a[" << p.aDim << "] s["
              << p.sDim << "]: " << p.code.size() << " instructions, " << p.slotCount() << " slots"
              << (p.hasControlFlow() ? ", control flow" : "") << "\n";
}

// --eval: value, status and attributes; 2 on a domain error or the loop cap.
int evalAtPoint(const hfc::Program& p, const std::string& model, std::vector<double> point,
                std::vector<double> params) {
  if (static_cast<int>(params.size()) > p.aDim)
    std::cerr << "hfc: warning: " << params.size() << " parameters given, the object has a["
              << p.aDim << "]; the extra ones are ignored\n";
  params.resize(std::max(1, p.aDim), 0.0);
  point.resize(std::max<size_t>(point.size(), static_cast<size_t>(p.xDim)), 0.0);
  hfc::PointEvaluator ev(p);
  hfc::PointResult r = ev.eval(point, params);
  char buf[64];
  if (r.status != hfc::EvalStatus::Ok) {
    bool cap = r.status == hfc::EvalStatus::LoopCap;
    std::cout << "status " << (cap ? "loop-cap" : "domain-error") << "\n";
    std::cout << "error " << r.error << "\n";
    std::cerr << model << ": " << (cap ? "loop iteration cap reached: " : "domain error: ")
              << r.error << "\n";
    return 2;
  }
  std::snprintf(buf, sizeof buf, "%.17g", r.value);
  std::cout << "value " << buf << "\nstatus ok\n";
  for (size_t i = 0; i < r.attrs.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g", r.attrs[i]);
    std::cout << "s[" << i + 1 << "] " << buf << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  hfc::CommandLine cl;
  if (std::optional<int> stop = hfc::parseCommandLine(argc, argv, cl)) return *stop;
  if (!cl.conformDir.empty()) return runConform(cl.conformDir);
  if (cl.dump == hfc::Dump::Tokens || cl.dump == hfc::Dump::Ast)
    return dumpFrontEnd(cl.model, cl.dump);

  std::optional<hfc::Program> p = compileModel(cl.model, cl.compile);
  if (!p) return 1;
  dumpProgram(*p, cl.dump, cl.point.has_value());
  return cl.point ? evalAtPoint(*p, cl.model, *cl.point, cl.params) : 0;
}
