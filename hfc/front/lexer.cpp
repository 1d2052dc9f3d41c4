// Lexer: a hand-written scanner following int_scanner.c character by character.
#include "hfc/front/lexer.h"

#include <cctype>
#include <cmath>
#include <cstdio>

namespace hfc {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isAlpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

Tok keyword(const std::string& s) {
  static const struct {
    const char* name;
    Tok tok;
  } kWords[] = {
      {"x", Tok::X},
      {"a", Tok::A},
      {"s", Tok::S},
      {"array", Tok::KwArray},
      {"if", Tok::KwIf},
      {"then", Tok::KwThen},
      {"else", Tok::KwElse},
      {"endif", Tok::KwEndIf},
      {"while", Tok::KwWhile},
      {"loop", Tok::KwLoop},
      {"endloop", Tok::KwEndLoop},
      {"and", Tok::KwAnd},
      {"or", Tok::KwOr},
      {"not", Tok::KwNot},
      {"xor", Tok::KwXor},
  };
  for (const auto& w : kWords)
    if (s == w.name) return w.tok;
  return Tok::Ident;
}

class Lexer {
 public:
  Lexer(const SourceText& src, DiagSink& d, const IsFunctionName& f)
      : s_(src.text()), diags_(d), isFunction_(f) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    for (;;) {
      skipBlanks();
      Token t;
      t.loc = {line_, col_};
      if (i_ >= s_.size()) {
        t.kind = Tok::End;
        out.push_back(t);
        return out;
      }
      if (!scan(t)) continue;  // a comment
      out.push_back(std::move(t));
    }
  }

 private:
  char peek(size_t k = 0) const { return i_ + k < s_.size() ? s_[i_ + k] : '\0'; }
  void advance() {
    if (s_[i_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++i_;
  }

  void skipBlanks() {
    while (i_ < s_.size()) {
      char c = s_[i_];
      if (c == ' ' || c == '\t' || c == '\n') {
        advance();
      } else if (c == '\r') {
        if (!crWarned_) {
          crWarned_ = true;
          diags_.warning({line_, col_},
                         "carriage return accepted as white space [crlf]: the original HyperFun "
                         "interpreter rejects CR/CRLF line ends (documented deviation)");
        }
        advance();
      } else {
        break;
      }
    }
  }

  void single(Token& t, Tok k) {
    t.kind = k;
    t.text = std::string(1, peek());
    advance();
  }
  void maybeEq(Token& t, Tok plain, Tok withEq) {
    t.text = std::string(1, peek());
    advance();
    if (peek() == '=') {
      t.text += '=';
      advance();
      t.kind = withEq;
    } else {
      t.kind = plain;
    }
  }

  // Returns false for a comment (no token).
  bool scan(Token& t) {
    char c = peek();
    switch (c) {
      case '^': single(t, Tok::Caret); return true;
      case '+': single(t, Tok::Plus); return true;
      case '~': single(t, Tok::Tilde); return true;
      case '*': single(t, Tok::Star); return true;
      case '&': single(t, Tok::Amp); return true;
      case '|': single(t, Tok::Bar); return true;
      case '\\': single(t, Tok::Backslash); return true;
      case '@': single(t, Tok::At); return true;
      case ',': single(t, Tok::Comma); return true;
      case ';': single(t, Tok::Semicolon); return true;
      case '=': single(t, Tok::Assign); return true;
      case '(': single(t, Tok::LParen); return true;
      case ')': single(t, Tok::RParen); return true;
      case '[': single(t, Tok::LBracket); return true;
      case ']': single(t, Tok::RBracket); return true;
      case '{': single(t, Tok::LBrace); return true;
      case '}': single(t, Tok::RBrace); return true;
      case '/': maybeEq(t, Tok::Slash, Tok::NotEq); return true;
      case '<': maybeEq(t, Tok::Less, Tok::LessEq); return true;
      case '>': maybeEq(t, Tok::Greater, Tok::GreaterEq); return true;
      case '-':
        if (peek(1) == '-') {  // comment to end of line
          while (i_ < s_.size() && s_[i_] != '\n') advance();
          return false;
        }
        single(t, Tok::Minus);
        return true;
      case '"': scanString(t); return true;
      default: break;
    }
    if (isDigit(c) || c == '.') {
      scanNumber(t);
      return true;
    }
    if (isAlpha(c)) {
      scanName(t);
      return true;
    }
    t.kind = Tok::Illegal;
    char buf[64];
    unsigned char uc = static_cast<unsigned char>(c);
    if (uc >= 32 && uc < 127)
      std::snprintf(buf, sizeof buf, "unknown character '%c'", c);
    else
      std::snprintf(buf, sizeof buf, "unknown character (byte 0x%02x)", uc);
    diags_.error(t.loc, buf);
    t.text = std::string(1, c);
    advance();
    return true;
  }

  void scanString(Token& t) {
    advance();  // opening quote
    std::string v;
    while (i_ < s_.size() && s_[i_] != '"' && s_[i_] != '\n') {
      v += s_[i_];
      advance();
    }
    if (peek() != '"' || v.size() >= static_cast<size_t>(kMaxIdentifierLength)) {
      t.kind = Tok::Illegal;
      diags_.error(t.loc, "second quotation mark expected");
      if (peek() == '"') advance();
      return;
    }
    advance();
    t.kind = Tok::String;
    t.text = std::move(v);
  }

  void scanName(Token& t) {
    std::string v;
    while (i_ < s_.size() && (isAlpha(s_[i_]) || isDigit(s_[i_]) || s_[i_] == '_')) {
      v += static_cast<char>(std::tolower(static_cast<unsigned char>(s_[i_])));
      advance();
    }
    t.text = v;
    if (v.size() > static_cast<size_t>(kMaxIdentifierLength)) {
      t.kind = Tok::Illegal;
      diags_.error(t.loc, "very long identifier (more than 256 characters)");
      return;
    }
    t.kind = keyword(v);
    if (t.kind == Tok::Ident && isFunction_ && isFunction_(v)) t.kind = Tok::Function;
  }

  // digits[.digits][(e|E)[+|-]digits] or .digits...: the reference's grammar and value.
  void scanNumber(Token& t) {
    size_t start = i_;
    bool error = false;
    bool intPart = false;
    if (peek() != '.') {
      intPart = true;
      if (peek() == '0' && isDigit(peek(1))) error = true;
      while (isDigit(peek())) advance();
    }
    if (peek() == '.') {
      advance();
      if (isDigit(peek())) {
        while (isDigit(peek())) advance();
      } else if (!intPart) {
        error = true;
      }
    }
    if (!error && (peek() == 'e' || peek() == 'E')) {
      advance();
      if (peek() == '+' || peek() == '-') advance();
      if (peek() == '0' || !isDigit(peek())) error = true;
      while (isDigit(peek())) advance();
    }
    if (error) {
      // Consume the rest of the malformed literal so recovery starts after it.
      while (isDigit(peek()) || peek() == '.' || isAlpha(peek())) advance();
    }
    t.text = s_.substr(start, i_ - start);
    if (error) {
      t.kind = Tok::Illegal;
      diags_.error(t.loc, "wrong format of number '" + t.text + "'" +
                              " (no leading zeros, no exponent starting with 0)");
      return;
    }
    t.kind = Tok::Number;
    t.value = referenceNumberValue(t.text);
    size_t e = t.text.find_first_of("eE");
    if (e != std::string::npos && e + 3 < t.text.size() && t.text[e + 1] == '-')
      diags_.warning(t.loc, "exponent of '" + t.text +
                                "' is converted as the original does "
                                "(digits after the first are added, not subtracted)");
  }

  const std::string& s_;
  DiagSink& diags_;
  const IsFunctionName& isFunction_;
  size_t i_ = 0;
  int line_ = 1, col_ = 1;
  bool crWarned_ = false;
};

}  // namespace

double referenceNumberValue(std::string_view lit) {
  // int_scanner.c: v = v*10 + d; fraction v += d/t with t = 10, 100, ...; exponent
  // v *= exp(e*log(10)). Inexact on purpose: this is what the reference computes.
  double v = 0.0;
  size_t i = 0;
  while (i < lit.size() && isDigit(lit[i])) v = v * 10.0 + (lit[i++] - '0');
  if (i < lit.size() && lit[i] == '.') {
    ++i;
    double t = 10.0;
    while (i < lit.size() && isDigit(lit[i])) {
      v = v + (lit[i++] - '0') / t;
      t = t * 10.0;
    }
  }
  if (i < lit.size() && (lit[i] == 'e' || lit[i] == 'E')) {
    ++i;
    double sign = 1.0;
    if (i < lit.size() && (lit[i] == '+' || lit[i] == '-')) sign = lit[i++] == '-' ? -1.0 : 1.0;
    double e = 0.0;
    bool first = true;
    while (i < lit.size() && isDigit(lit[i])) {
      if (first) {
        e = sign * (lit[i++] - '0');
        first = false;
      } else {
        e = e * 10.0 + (lit[i++] - '0');
      }
    }
    v = v * std::exp(e * std::log(10.0));
  }
  return v;
}

std::vector<Token> lexSource(const SourceText& src, DiagSink& diags,
                             const IsFunctionName& isFunction) {
  Lexer lx(src, diags, isFunction);
  return lx.run();
}

}  // namespace hfc
