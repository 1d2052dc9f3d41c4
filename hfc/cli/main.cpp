// The hfc command: compile a HyperFun model, dump its stages, evaluate it at a point, or run
// a conformance directory. Exit codes: 0 ok, 1 compile error / failures, 2 domain error at
// --eval, 64 usage error.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "hfc/cli/conformance.h"
#include "hfc/compile.h"
#include "hfc/eval/evaluators.h"
#include "hfc/lower/front_end.h"
#ifdef HFC_HAVE_GLSL
#include "hfc/glsl/glsl_emitter.h"
#endif

namespace {

const char* kUsage =
    "usage: hfc MODEL.hf [--object NAME] [--param a1,a2,...] [--dump tokens|ast|ir|glsl]\n"
    "                    [--eval X,Y,Z[,W]] [--no-opt] [--loop-cap N]\n"
    "       hfc conform DIR\n"
    "  --object NAME  compile object NAME (default: my_model if present, else the first object;\n"
    "                 an unknown NAME is an error that lists the objects of the file)\n"
    "  --param LIST   values of a[1], a[2], ... for --eval (missing ones are 0)\n"
    "  --dump WHAT    print the tokens, the AST, the optimised IR or the GLSL code\n"
    "  --eval POINT   evaluate at the point: prints value, status and attributes s[1..K]\n"
    "  --no-opt       skip the optimisation passes\n"
    "  --loop-cap N   iteration cap of every while loop (default 100000)\n";

bool parseList(const std::string& s, std::vector<double>* out) {
  out->clear();
  size_t p = 0;
  while (p <= s.size()) {
    size_t e = s.find(',', p);
    if (e == std::string::npos) e = s.size();
    std::string item = s.substr(p, e - p);
    char* end = nullptr;
    double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0') return false;
    out->push_back(v);
    p = e + 1;
  }
  return true;
}

void printDiagnostics(const std::vector<hfc::Diagnostic>& ds) {
  for (const hfc::Diagnostic& d : ds) std::cerr << hfc::formatDiagnostic(d);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "-h" || args[0] == "--help") {
    std::cerr << kUsage;
    return args.empty() ? 64 : 0;
  }
  if (args[0] == "conform") {
    if (args.size() != 2) {
      std::cerr << kUsage;
      return 64;
    }
    hfc::ConformanceSummary s = hfc::runConformance(args[1], std::cout);
    return (s.failed == 0 && s.passed > 0) ? 0 : 1;
  }

  std::string model, dump, object;
  std::vector<double> params, point;
  bool haveEval = false;
  hfc::CompileOptions opts;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* flag) -> std::string {
      if (i + 1 >= args.size()) {
        std::cerr << "hfc: " << flag << " needs a value\n" << kUsage;
        std::exit(64);
      }
      return args[++i];
    };
    if (a == "--object") {
      opts.objectName = value("--object");
    } else if (a == "--param") {
      if (!parseList(value("--param"), &params)) {
        std::cerr << "hfc: --param expects numbers separated by commas\n";
        return 64;
      }
    } else if (a == "--eval") {
      if (!parseList(value("--eval"), &point) || point.size() < 1 || point.size() > 4) {
        std::cerr << "hfc: --eval expects 1 to 4 numbers separated by commas\n";
        return 64;
      }
      haveEval = true;
    } else if (a == "--dump") {
      dump = value("--dump");
      if (dump != "tokens" && dump != "ast" && dump != "ir" && dump != "glsl") {
        std::cerr << "hfc: --dump expects tokens, ast, ir or glsl\n";
        return 64;
      }
    } else if (a == "--no-opt") {
      opts.optimize = false;
    } else if (a == "--loop-cap") {
      opts.loopCap = std::atoi(value("--loop-cap").c_str());
      if (opts.loopCap < 1) opts.loopCap = 1;
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "hfc: unknown option " << a << "\n" << kUsage;
      return 64;
    } else if (model.empty()) {
      model = a;
    } else {
      std::cerr << "hfc: more than one model file given\n";
      return 64;
    }
  }
  if (model.empty()) {
    std::cerr << kUsage;
    return 64;
  }

  if (dump == "tokens" || dump == "ast") {
    std::string text, error;
    if (!hfc::readFileText(model, &text, &error)) {
      std::cerr << "hfc: " << error << "\n";
      return 1;
    }
    hfc::FrontEndResult fe = hfc::runFrontEnd(text, model);
    std::cout << (dump == "tokens" ? hfc::dumpTokens(fe.tokens) : hfc::dumpAst(fe.module));
    printDiagnostics(fe.diags->diagnostics());
    return fe.diags->hasErrors() ? 1 : 0;
  }

  hfc::CompiledModel m = hfc::compileFile(model, opts);
  printDiagnostics(m.diagnostics);
  if (!m.ok) {
    int errors = 0;
    for (const hfc::Diagnostic& d : m.diagnostics) errors += d.severity == hfc::Diagnostic::Severity::Error;
    std::cerr << model << ": " << errors << " error" << (errors == 1 ? "" : "s") << "\n";
    return 1;
  }
  const hfc::Program& p = m.program;
  if (dump == "ir") std::cout << hfc::printProgram(p);
  if (dump == "glsl") {
#ifdef HFC_HAVE_GLSL
    std::cout << hfc::emitGlsl(p).code;
#else
    std::cerr << "hfc: this build has no GLSL emitter\n";
    return 1;
#endif
  }
  if (!haveEval) {
    if (dump.empty())
      std::cout << "object " << p.objectName << " x[" << p.xDim << "] a[" << p.aDim << "] s[" << p.sDim << "]: "
                << p.code.size() << " instructions, " << p.slotCount() << " slots"
                << (p.hasControlFlow() ? ", control flow" : "") << "\n";
    return 0;
  }
  if (static_cast<int>(params.size()) > p.aDim)
    std::cerr << "hfc: warning: " << params.size() << " parameters given, the object has a[" << p.aDim
              << "]; the extra ones are ignored\n";
  params.resize(std::max(1, p.aDim), 0.0);
  point.resize(std::max<size_t>(point.size(), static_cast<size_t>(p.xDim)), 0.0);
  hfc::PointEvaluator ev(p);
  hfc::PointResult r = ev.eval(point, params);
  char buf[64];
  if (r.status != hfc::EvalStatus::Ok) {
    std::cout << "status " << (r.status == hfc::EvalStatus::LoopCap ? "loop-cap" : "domain-error") << "\n";
    std::cout << "error " << r.error << "\n";
    std::cerr << model << ": " << (r.status == hfc::EvalStatus::LoopCap ? "loop iteration cap reached: " : "domain error: ")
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
