// hfc's options on CLI11; values are checked while parsing, so an error names its option.
#include "hfc/cli/options.h"

#include <CLI/CLI.hpp>

#include <charconv>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "git_commit.h"

namespace hfc {

namespace {

// HFC_VERSION comes from CMake, FREP_GIT_COMMIT from git_commit.h (the commit built).
const char* const kVersion = "hfc (frep " HFC_VERSION ", git " FREP_GIT_COMMIT ")";

// Finite numbers separated by commas (strtod syntax each); false on an empty, malformed or
// non-finite (nan, inf) item.
bool parseList(const std::string& s, std::vector<double>* out) {
  out->clear();
  size_t p = 0;
  while (p <= s.size()) {
    size_t e = s.find(',', p);
    if (e == std::string::npos) e = s.size();
    std::string item = s.substr(p, e - p);
    char* end = nullptr;
    double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v)) return false;
    out->push_back(v);
    p = e + 1;
  }
  return true;
}

void addModelOptions(CLI::App& app, CommandLine& o) {
  app.add_option("MODEL", o.model, "the HyperFun model (.hf) to compile")->type_name("FILE");
  app.add_option("--object", o.compile.objectName,
                 "compile object NAME; default: my_model if present, else the first object (an "
                 "unknown NAME is an error that lists the objects of the file)")
      ->type_name("NAME");
  app.add_option_function<std::string>(
         "--param",
         [&o](const std::string& v) {
           if (!parseList(v, &o.params))
             throw CLI::ValidationError(
                 "--param", "expects finite numbers separated by commas, got '" + v + "'");
         },
         "values of a[1],a[2],... for --eval; default: all 0 (so are missing ones)")
      ->type_name("a1,a2,...");
  app.add_option_function<std::string>(
         "--dump",
         [&o](const std::string& v) {
           if (v == "tokens")
             o.dump = Dump::Tokens;
           else if (v == "ast")
             o.dump = Dump::Ast;
           else if (v == "ir")
             o.dump = Dump::Ir;
           else if (v == "glsl")
             o.dump = Dump::Glsl;
           else
             throw CLI::ValidationError("--dump",
                                        "expects tokens, ast, ir or glsl, got '" + v + "'");
         },
         "print the tokens or the AST (of every object), or the optimised IR or the GLSL of the "
         "selected object; default: a one-line summary of the object")
      ->type_name("tokens|ast|ir|glsl");
  app.add_option_function<std::string>(
         "--eval",
         [&o](const std::string& v) {
           std::vector<double> p;
           if (!parseList(v, &p) || p.empty() || p.size() > 4)
             throw CLI::ValidationError(
                 "--eval", "expects 1 to 4 numbers separated by commas, got '" + v + "'");
           o.point = p;
         },
         "evaluate at the point (missing coordinates are 0) with the strict point evaluator: "
         "prints value, status and s[1..K]; default: no evaluation")
      ->type_name("X,Y,Z[,W]");
  app.add_flag_callback(
      "--no-opt", [&o] { o.compile.optimize = false; },
      "skip the optimisation passes; default: optimise");
  app.add_option_function<std::string>(
         "--loop-cap",
         [&o](const std::string& v) {
           int n = 0;
           auto r = std::from_chars(v.data(), v.data() + v.size(), n);
           if (r.ec != std::errc() || r.ptr != v.data() + v.size() || n < 1)
             throw CLI::ValidationError("--loop-cap", "expects an integer >= 1, got '" + v + "'");
           o.compile.loopCap = n;
         },
         "iteration cap of every while loop; default: " + std::to_string(kDefaultLoopCap))
      ->type_name("N");
}

int usageError(const std::string& message) {
  std::cerr << "hfc: " << message << "\nRun 'hfc --help' for the options.\n";
  return kUsageExit;
}

// CLI11's words for an argument nobody takes, in hfc's.
std::string extrasMessage(const std::vector<std::string>& extras, bool conform) {
  for (const std::string& a : extras)
    if (a.size() > 1 && a[0] == '-') return "unknown option " + a.substr(0, a.find('='));
  if (extras.empty()) return "unexpected argument";
  if (conform) return "conform takes one directory, got also '" + extras.front() + "'";
  return "more than one model file given ('" + extras.front() + "')";
}

}  // namespace

std::optional<int> parseCommandLine(int argc, char** argv, CommandLine& out) {
  CLI::App app(
      "hfc: the HyperFun compiler: compile a model, print its stages, evaluate it at a "
      "point, or run a conformance directory",
      "hfc");
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.set_help_flag("-h,--help", "print this help (every option with its default), then exit");
  app.set_version_flag("--version", kVersion, "print the version and the git commit, then exit");
  app.footer(
      "Exit codes: 0 ok; 1 compile error or conformance failures; 2 domain error or loop\n"
      "cap at --eval; 64 usage mistake. See docs/hfc.md.");
  addModelOptions(app, out);
  CLI::App* conform = app.add_subcommand(
      "conform",
      "run every NAME.hf/NAME.expect pair of a conformance directory; exit 1 if any fails");
  conform->add_option("DIR", out.conformDir, "the conformance directory")
      ->required()
      ->type_name("DIR");

  if (argc < 2) {
    std::cerr << app.help();
    return kUsageExit;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ExtrasError&) {
    return usageError(extrasMessage(app.remaining(true), conform->parsed()));
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    return usageError(e.what());
  }
  if (conform->parsed()) {
    if (!out.model.empty()) return usageError("conform takes a directory, not a model");
    return std::nullopt;
  }
  if (out.model.empty()) {
    std::cerr << app.help();
    return kUsageExit;
  }
  return std::nullopt;
}

}  // namespace hfc
