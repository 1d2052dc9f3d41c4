// DiagSink and formatDiagnostic: one diagnostic = position, message, source line, caret.
#include "hfc/front/diagnostics.h"

#include <algorithm>

namespace hfc {

void DiagSink::add(Diagnostic::Severity sev, SourceLoc loc, const std::string& message) {
  if (sev == Diagnostic::Severity::Error) {
    if (errors_ > kMaxErrors) return;
    if (errors_ == kMaxErrors) {
      ++errors_;
      diags_.push_back({sev, src_.fileName(), loc, "too many errors, stopping", ""});
      return;
    }
    ++errors_;
  }
  Diagnostic d;
  d.severity = sev;
  d.file = src_.fileName();
  d.loc = loc;
  d.message = message;
  d.sourceLine = std::string(src_.line(loc.line));
  diags_.push_back(std::move(d));
}

void DiagSink::error(SourceLoc loc, const std::string& m) {
  add(Diagnostic::Severity::Error, loc, m);
}
void DiagSink::warning(SourceLoc loc, const std::string& m) {
  add(Diagnostic::Severity::Warning, loc, m);
}
void DiagSink::note(SourceLoc loc, const std::string& m) {
  add(Diagnostic::Severity::Note, loc, m);
}

void DiagSink::sortByPosition() {
  std::stable_sort(diags_.begin(), diags_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    if (a.loc.line != b.loc.line) return a.loc.line < b.loc.line;
    return a.loc.col < b.loc.col;
  });
}

std::string formatDiagnostic(const Diagnostic& d) {
  const char* sev = d.severity == Diagnostic::Severity::Error     ? "error"
                    : d.severity == Diagnostic::Severity::Warning ? "warning"
                                                                  : "note";
  std::string out = d.file.empty() ? std::string("<input>") : d.file;
  if (d.loc.line > 0) {
    out.append(":").append(std::to_string(d.loc.line));
    if (d.loc.col > 0) out.append(":").append(std::to_string(d.loc.col));
  }
  out.append(": ").append(sev).append(": ").append(d.message).append("\n");
  if (d.loc.line > 0 && !d.sourceLine.empty()) {
    // Printable copy of the line (tabs kept so the caret lines up; control bytes shown as ' ').
    std::string line = d.sourceLine;
    for (char& c : line)
      if (static_cast<unsigned char>(c) < 32 && c != '\t') c = ' ';
    if (line.size() > 400) line.resize(400);
    out.append("  ").append(line).append("\n  ");
    int col = d.loc.col > 0 ? d.loc.col : 1;
    for (int i = 1; i < col && i <= static_cast<int>(line.size()); ++i)
      out += line[i - 1] == '\t' ? '\t' : ' ';
    out += "^\n";
  }
  return out;
}

}  // namespace hfc
