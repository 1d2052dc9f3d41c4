// The frep command: `frep render | compare | validate` (docs/frep_command.md), parsed by CLI11
// with its exit codes mapped onto frep's: help and --version 0, a usage mistake kUsageExit.
#include <CLI/CLI.hpp>

#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "app/animate_command.h"
#include "app/bench_command.h"
#include "app/commands.h"
#include "app/gpu_budget.h"
#include "app/options.h"
#include "app/view_command.h"
#include "git_commit.h"

namespace {

// FREP_VERSION comes from CMake, FREP_GIT_COMMIT from git_commit.h (the commit built).
const char* const kVersion = "frep " FREP_VERSION " (git " FREP_GIT_COMMIT ")";

int usageError(const std::string& where, const std::string& message) {
  std::cerr << where << ": " << message << "\nRun '" << where << " --help' for the options.\n";
  return frep::kUsageExit;
}

// CLI11's words for an argument nobody takes, in frep's.
std::string extrasMessage(const std::vector<std::string>& extras) {
  for (const std::string& a : extras)
    if (a.size() > 1 && a[0] == '-') return "unknown option " + a.substr(0, a.find('='));
  return extras.empty() ? "unexpected argument" : "unexpected argument '" + extras.front() + "'";
}

// After an abandoned GPU compile (app/gpu_budget.h) the process ends at once with `rc`: the
// driver's exit handlers would otherwise run under the thread still compiling.
int endProcess(int rc) {
  if (!frep::gpuThreadAbandoned()) return rc;
  std::cout.flush();
  std::cerr.flush();
  std::_Exit(rc);
}

// A sub-command: its CLI11 declaration and what runs it once its options are parsed.
struct Command {
  CLI::App* cli;
  std::function<int()> run;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("frep: ray casting of HyperFun (FRep) models", "frep");
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.set_help_flag("-h,--help", "print this help (every option with its default), then exit");
  app.set_version_flag("--version", kVersion, "print the version and the git commit, then exit");
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success; 1 failure (model, scene or render error, comparison over its\n"
      "thresholds); 2 usage mistake, or an input compare/validate cannot compare.\n"
      "Each command's options: frep COMMAND --help. See docs/frep_command.md.");

  frep::RenderOptions render;
  frep::CompareCommandOptions compare;
  frep::ValidateOptions validate;
  frep::ViewOptions view;
  frep::AnimateOptions animate;
  frep::BenchOptions bench;
  const std::vector<Command> commands{
      {frep::addRenderCommand(app, render), [&] { return frep::runRender(render); }},
      {frep::addCompareCommand(app, compare), [&] { return frep::runCompare(compare); }},
      {frep::addValidateCommand(app, validate), [&] { return frep::runValidate(validate); }},
      {frep::addViewCommand(app, view), [&] { return frep::runView(view); }},
      {frep::addAnimateCommand(app, animate), [&] { return frep::runAnimate(animate); }},
      {frep::addBenchCommand(app, bench), [&] { return frep::runBench(bench); }},
  };

  if (argc < 2) {
    std::cerr << app.help();
    return frep::kUsageExit;
  }
  std::string cmd = argv[1];
  if (cmd == "help") {
    std::cout << app.help();
    return 0;
  }
  const Command* chosen = nullptr;
  for (const Command& c : commands)
    if (c.cli->get_name() == cmd) chosen = &c;
  if (!chosen && cmd[0] != '-') {
    std::cerr << "frep: unknown command '" << cmd << "'\n" << app.help();
    return frep::kUsageExit;
  }
  std::string where = chosen ? "frep " + cmd : "frep";

  try {
    app.parse(argc, argv);
  } catch (const CLI::ExtrasError&) {
    return usageError(where, extrasMessage(app.remaining(true)));
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    // `frep --bogus`: the missing command is reported before the stray option; name the option.
    if (!chosen && !app.remaining().empty())
      return usageError(where, extrasMessage(app.remaining()));
    return usageError(where, e.what());
  }

  try {
    return endProcess(chosen ? chosen->run() : frep::kUsageExit);
  } catch (const frep::UsageError& e) {
    return endProcess(usageError(where, e.what()));
  } catch (const std::exception& e) {
    std::cerr << "frep: error: " << e.what() << "\n";
    return endProcess(1);
  }
}
