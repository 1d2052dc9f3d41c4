// Tokens of HyperFun (int_scanner.c of the original): names are lower-cased; x, a, s, the
// keywords and every callable function name are reserved tokens of their own.
#pragma once

#include <string>
#include <vector>

#include "hfc/ir/ir.h"

namespace hfc {

enum class Tok : uint8_t {
  End,
  Illegal,  // Illegal: a lexical error already reported by the lexer
  Number,
  String,
  Ident,
  Function,
  X,
  A,
  S,  // the special arrays
  KwArray,
  KwIf,
  KwThen,
  KwElse,
  KwEndIf,
  KwWhile,
  KwLoop,
  KwEndLoop,
  KwAnd,
  KwOr,
  KwNot,
  KwXor,
  Plus,
  Minus,
  Star,
  Slash,
  Caret,
  Bar,
  Amp,
  Backslash,
  Tilde,
  At,
  Assign,
  NotEq,
  Less,
  LessEq,
  Greater,
  GreaterEq,
  LParen,
  RParen,
  LBracket,
  RBracket,
  LBrace,
  RBrace,
  Comma,
  Semicolon,
};

const char* tokName(Tok t);  // "identifier", "'('", "\"then\"", ...

struct Token {
  Tok kind = Tok::End;
  SourceLoc loc;
  std::string text;    // lower-cased name / string contents / source spelling of a number
  double value = 0.0;  // Number: the reference scanner's (inexact) value
};

// One line per token: "LINE:COL KIND TEXT [= VALUE]". Used by --dump tokens.
std::string dumpTokens(const std::vector<Token>& tokens);

}  // namespace hfc
