// A PNG decoded once with libpng's simplified API, which keeps its messages in the result
// instead of printing them: a corrupt file then fails with libpng's reason in frep's message
// and nothing raw on stderr (OpenImageIO's PNG reader lets libpng print its own line first).
#pragma once

#include <string>

namespace frep {

// "" when `path` is not a PNG file or decodes cleanly; else libpng's reason.
std::string pngProblem(const std::string& path);

}  // namespace frep
