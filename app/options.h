// Command-line pieces shared by the frep sub-commands, over CLI11: the usage error and its
// exit code, and typed options (numbers, named choices) whose errors name the option.
#pragma once

#include <CLI/CLI.hpp>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace frep {

// The exit code of every usage mistake (docs/frep_command.md).
constexpr int kUsageExit = 2;

// A usage mistake found after parsing: printed as "frep CMD: message", exit code kUsageExit.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A finite number in [lo, hi] (hi may be infinite), the whole value read as one number.
CLI::Option* addNumber(CLI::App& cmd, const std::string& name, double& target, double lo, double hi,
                       const std::string& description);

// An integer in [lo, hi].
CLI::Option* addInteger(CLI::App& cmd, const std::string& name, int& target, int lo, int hi,
                        const std::string& description);

// A value read by `parse` (which throws std::invalid_argument with a message without the
// option's name); the error is reported as "NAME: message".
template <class T, class Parse>
CLI::Option* addParsed(CLI::App& cmd, const std::string& name, T& target, Parse parse,
                       const std::string& description) {
  return cmd.add_option_function<std::string>(
      name,
      [&target, parse, name](const std::string& v) {
        try {
          target = parse(v);
        } catch (const std::invalid_argument& e) {
          throw CLI::ValidationError(name, e.what());
        }
      },
      description);
}

// One of the named `choices`; any other name is an error "NAME: expected EXPECTED, got 'x'".
template <class E>
CLI::Option* addChoice(CLI::App& cmd, const std::string& name, E& target,
                       std::vector<std::pair<std::string, E>> choices, const std::string& expected,
                       const std::string& description) {
  return addParsed(
      cmd, name, target,
      [choices, expected](const std::string& v) {
        for (const auto& [n, e] : choices)
          if (n == v) return e;
        throw std::invalid_argument("expected " + expected + ", got '" + v + "'");
      },
      description);
}

}  // namespace frep
