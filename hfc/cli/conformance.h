// The conformance runner behind `hfc conform DIR` (format: ../shared/conformance/README.md):
// parse-error cases must be rejected with a diagnostic on the same line (or accepted with a
// documented deviation warning, e.g. crlf); value cases must select the same object and give,
// with the strict point evaluator, the same value and attributes (|d| <= 1e-9*max(1,|ref|))
// or a domain error where the reference had a run-time error.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace hfc {

struct ConformanceCaseResult {
  std::string name;
  bool passed = false;
  std::vector<std::string> failures;  // "case point: expected ..., got ..."
  std::string note;                   // e.g. "accepted with deviation warning crlf"
};

struct ConformanceSummary {
  int passed = 0, failed = 0;
  std::vector<ConformanceCaseResult> cases;
};

// Runs one case: `hfPath` and its `.expect` next to it.
ConformanceCaseResult runConformanceCase(const std::string& hfPath, const std::string& expectPath);

// Runs every NAME.hf with a NAME.expect in `dir` (sorted by name). Writes each failure and
// the final "N passed, M failed" line to `log`.
ConformanceSummary runConformance(const std::string& dir, std::ostream& log);

}  // namespace hfc
