// Command-line options of the frep sub-commands: `--name value`, `--name=value`, bare flags
// and positional arguments, each command declaring what it accepts.
#pragma once

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace frep {

// A usage mistake: printed with the command's usage line, exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct OptionSpec {
  std::set<std::string> withValue;  // e.g. "--size"
  std::set<std::string> flags;      // e.g. "--reference"
};

class Args {
 public:
  // Parses argv[first..argc). Throws UsageError on an unknown option or a missing value.
  Args(int argc, char** argv, int first, const OptionSpec& spec);

  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  std::string get(const std::string& name, const std::string& fallback = "") const;
  // Numeric values; throw UsageError naming the option on a bad number.
  double getDouble(const std::string& name, double fallback) const;
  int getInt(const std::string& name, int fallback, int lo, int hi) const;

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
};

}  // namespace frep
