// Test helpers for the front end: a small fixed function table (so lexer/parser tests do
// not depend on the library) and a one-call parse.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hfc/front/ast.h"
#include "hfc/front/diagnostics.h"
#include "hfc/front/lexer.h"
#include "hfc/front/parser.h"

namespace hfc::test {

inline bool fakeSignatures(std::string_view n, std::vector<ArgKind>* p) {
  using K = ArgKind;
  std::vector<K> sig;
  if (n == "sin" || n == "sqrt" || n == "sign")
    sig = {K::Real};
  else if (n == "max" || n == "min")
    sig = {K::Real, K::Real};
  else if (n == "hfsphere")
    sig = {K::Array, K::Array, K::Real};
  else if (n == "hfshift3d")
    sig = {K::Array, K::Real, K::Real, K::Real};
  else
    return false;
  if (p) *p = sig;
  return true;
}

struct Parsed {
  std::unique_ptr<SourceText> src;
  std::unique_ptr<DiagSink> diags;
  std::vector<Token> tokens;
  Module module;
  std::vector<int> errorLines() const {
    std::vector<int> v;
    for (const Diagnostic& d : diags->diagnostics())
      if (d.severity == Diagnostic::Severity::Error) v.push_back(d.loc.line);
    return v;
  }
  std::string firstError() const {
    for (const Diagnostic& d : diags->diagnostics())
      if (d.severity == Diagnostic::Severity::Error) return d.message;
    return {};
  }
};

inline Parsed parseText(const std::string& text) {
  Parsed r;
  r.src = std::make_unique<SourceText>(text, "t.hf");
  r.diags = std::make_unique<DiagSink>(*r.src);
  IsFunctionName isFn = [](std::string_view n) { return fakeSignatures(n, nullptr); };
  r.tokens = lexSource(*r.src, *r.diags, isFn);
  r.module = parseModule(r.tokens, *r.diags, FunctionSignatures(fakeSignatures));
  r.diags->sortByPosition();
  return r;
}

// Lexing only (no parse errors in the way).
inline Parsed lexText(const std::string& text) {
  Parsed r;
  r.src = std::make_unique<SourceText>(text, "t.hf");
  r.diags = std::make_unique<DiagSink>(*r.src);
  IsFunctionName isFn = [](std::string_view n) { return fakeSignatures(n, nullptr); };
  r.tokens = lexSource(*r.src, *r.diags, isFn);
  return r;
}

}  // namespace hfc::test
