// Diagnostics of the front end and the lowering: one Diagnostic (position, message, source
// line), the sink that collects them, and formatDiagnostic, which prints one as
// "file:line:col: error: message" + source line + caret.
#pragma once

#include <string>
#include <vector>

#include "hfc/front/source.h"
#include "hfc/ir/ir.h"

namespace hfc {

struct Diagnostic {
  enum class Severity { Error, Warning, Note } severity = Severity::Error;
  std::string file;
  SourceLoc loc;
  std::string message;
  std::string sourceLine;  // the offending line, for the caret display
};

// "file:line:col: error: message\n  source line\n  ^" (one per diagnostic).
std::string formatDiagnostic(const Diagnostic& d);

class DiagSink {
 public:
  explicit DiagSink(const SourceText& src) : src_(src) {}

  void error(SourceLoc loc, const std::string& message);
  void warning(SourceLoc loc, const std::string& message);
  void note(SourceLoc loc, const std::string& message);

  int errorCount() const { return errors_; }
  bool hasErrors() const { return errors_ > 0; }
  // After this many errors the rest are dropped (one "too many errors" line is kept).
  static constexpr int kMaxErrors = 50;
  bool saturated() const { return errors_ >= kMaxErrors; }

  const std::vector<Diagnostic>& diagnostics() const { return diags_; }
  // Orders by position (lexical errors are found before the parser's); stable.
  void sortByPosition();
  std::vector<Diagnostic> take() { return std::move(diags_); }
  const SourceText& source() const { return src_; }

 private:
  void add(Diagnostic::Severity sev, SourceLoc loc, const std::string& message);
  const SourceText& src_;
  std::vector<Diagnostic> diags_;
  int errors_ = 0;
};

}  // namespace hfc
