// SourceText: line table over the raw file text (LF ends lines; a CR before it is dropped).
#include "hfc/front/source.h"

namespace hfc {

SourceText::SourceText(std::string text, std::string fileName)
    : text_(std::move(text)), file_(std::move(fileName)) {
  lineStart_.push_back(0);
  for (size_t i = 0; i < text_.size(); ++i)
    if (text_[i] == '\n') lineStart_.push_back(i + 1);
}

std::string_view SourceText::line(int line) const {
  if (line < 1 || line > lineCount()) return {};
  size_t b = lineStart_[line - 1];
  size_t e = text_.find('\n', b);
  if (e == std::string::npos) e = text_.size();
  std::string_view v(text_.data() + b, e - b);
  while (!v.empty() && v.back() == '\r') v.remove_suffix(1);
  return v;
}

}  // namespace hfc
