// A source text with its line table: the caret display and the lexer both need line access.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace hfc {

class SourceText {
 public:
  SourceText(std::string text, std::string fileName);

  const std::string& text() const { return text_; }
  const std::string& fileName() const { return file_; }
  int lineCount() const { return static_cast<int>(lineStart_.size()); }
  // The text of 1-based line `line` without its line end ("" when out of range).
  std::string_view line(int line) const;

 private:
  std::string text_;
  std::string file_;
  std::vector<size_t> lineStart_;
};

}  // namespace hfc
