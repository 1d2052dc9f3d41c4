// Threshold options shared by `frep compare` and `frep validate`, and the common ending:
// print the report, write the diff image, return the exit code.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "app/compare.h"

namespace frep {

struct CompareOptions {
  std::string diffPath;  // "" for no diff image
  CompareThresholds thresholds;
};

// Adds --diff and the thresholds (defaults: CompareThresholds).
void addCompareOptions(CLI::App& cmd, CompareOptions& o);

// Checks --diff before any work: a .png or .exr name that is none of `inputs` (the files the
// command reads), so that the diff image cannot overwrite them. Throws UsageError.
void checkDiffPath(const CompareOptions& o, const std::vector<std::string>& inputs);

// Prints the report; writes the diff PNG when diffPath is set. 0 pass, 1 over, 2 error.
int reportComparison(const Frame& a, const Frame& b, const CompareOptions& o);

}  // namespace frep
