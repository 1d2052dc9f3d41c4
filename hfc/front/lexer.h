// The HyperFun lexer, exactly as the original scanner (int_scanner.c): only ' ', '\t', '\n'
// are white space, "--" starts a comment to the end of line, names are lower-cased,
// numbers are converted digit by digit (the reference's inexact algorithm, for bit parity),
// "007", "1e05", "1e0" are errors. Deviation (documented, warned as "crlf"): a carriage
// return is accepted as white space, where the original rejects it.
#pragma once

#include <functional>
#include <string_view>
#include <vector>

#include "hfc/front/diagnostics.h"
#include "hfc/front/source.h"
#include "hfc/front/token.h"

namespace hfc {

// True when the lower-case name is a callable function (built-in or hfLib): such names are
// lexed as Tok::Function and can never be variables.
using IsFunctionName = std::function<bool(std::string_view)>;

constexpr int kMaxIdentifierLength = 256;  // MAX_LENGTH_OF_STRING of the original

// Tokenises the whole source; always ends with one Tok::End. Lexical errors are reported to
// `diags` and produce Tok::Illegal tokens.
std::vector<Token> lexSource(const SourceText& src, DiagSink& diags,
                             const IsFunctionName& isFunction);

// The reference's number conversion of a well-formed literal (exposed for tests).
double referenceNumberValue(std::string_view literal);

}  // namespace hfc
