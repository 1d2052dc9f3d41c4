// Threshold options shared by `frep compare` and `frep validate`, and the common ending:
// print the report, write the diff image, return the exit code.
#pragma once

#include <string>

#include "frep/app/compare.h"
#include "frep/app/options.h"

namespace frep {

void addCompareOptions(OptionSpec& spec);  // --diff and the thresholds
CompareThresholds compareThresholds(const Args& args);

// Prints the report; writes the diff PNG when diffPath is set. 0 pass, 1 over, 2 error.
int reportComparison(const Frame& a, const Frame& b, const CompareThresholds& t,
                     const std::string& diffPath);

}  // namespace frep
