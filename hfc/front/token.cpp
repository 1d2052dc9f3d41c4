// Token names for messages and the --dump tokens listing.
#include "hfc/front/token.h"

#include <cstdio>

namespace hfc {

const char* tokName(Tok t) {
  switch (t) {
    case Tok::End: return "end of file";
    case Tok::Illegal: return "invalid token";
    case Tok::Number: return "number";
    case Tok::String: return "string";
    case Tok::Ident: return "identifier";
    case Tok::Function: return "function name";
    case Tok::X: return "\"x\"";
    case Tok::A: return "\"a\"";
    case Tok::S: return "\"s\"";
    case Tok::KwArray: return "\"array\"";
    case Tok::KwIf: return "\"if\"";
    case Tok::KwThen: return "\"then\"";
    case Tok::KwElse: return "\"else\"";
    case Tok::KwEndIf: return "\"endif\"";
    case Tok::KwWhile: return "\"while\"";
    case Tok::KwLoop: return "\"loop\"";
    case Tok::KwEndLoop: return "\"endloop\"";
    case Tok::KwAnd: return "\"and\"";
    case Tok::KwOr: return "\"or\"";
    case Tok::KwNot: return "\"not\"";
    case Tok::KwXor: return "\"xor\"";
    case Tok::Plus: return "'+'";
    case Tok::Minus: return "'-'";
    case Tok::Star: return "'*'";
    case Tok::Slash: return "'/'";
    case Tok::Caret: return "'^'";
    case Tok::Bar: return "'|'";
    case Tok::Amp: return "'&'";
    case Tok::Backslash: return "'\\'";
    case Tok::Tilde: return "'~'";
    case Tok::At: return "'@'";
    case Tok::Assign: return "'='";
    case Tok::NotEq: return "'/='";
    case Tok::Less: return "'<'";
    case Tok::LessEq: return "'<='";
    case Tok::Greater: return "'>'";
    case Tok::GreaterEq: return "'>='";
    case Tok::LParen: return "'('";
    case Tok::RParen: return "')'";
    case Tok::LBracket: return "'['";
    case Tok::RBracket: return "']'";
    case Tok::LBrace: return "'{'";
    case Tok::RBrace: return "'}'";
    case Tok::Comma: return "','";
    case Tok::Semicolon: return "';'";
  }
  return "?";
}

std::string dumpTokens(const std::vector<Token>& tokens) {
  std::string out;
  char buf[64];
  for (const Token& t : tokens) {
    out += std::to_string(t.loc.line) + ":" + std::to_string(t.loc.col) + " " + tokName(t.kind);
    if (!t.text.empty() && t.kind != Tok::End) out += " " + t.text;
    if (t.kind == Tok::Number) {
      std::snprintf(buf, sizeof buf, " = %.17g", t.value);
      out += buf;
    }
    out += "\n";
  }
  return out;
}

}  // namespace hfc
