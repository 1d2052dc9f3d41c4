// The compiler's stages one by one, for the hfc command's dumps and for tests: lexing and
// parsing with the library's function table, object selection with its message.
// compile.h's compileSource runs them all.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hfc/compile.h"
#include "hfc/front/ast.h"
#include "hfc/front/diagnostics.h"
#include "hfc/front/parser.h"
#include "hfc/front/source.h"
#include "hfc/front/token.h"

namespace hfc {

// Parameter kinds of every callable function, from hfc/lib/library.h.
FunctionSignatures libraryFunctionSignatures();

struct FrontEndResult {
  std::unique_ptr<SourceText> source;
  std::unique_ptr<DiagSink> diags;
  std::vector<Token> tokens;
  Module module;
};

FrontEndResult runFrontEnd(const std::string& sourceText, const std::string& fileName);

// Picks the object to compile (CompileOptions::objectName rule) or reports an error listing
// the objects of the file. Returns -1 on error.
int selectObjectOrReport(const Module& m, const std::string& requested, DiagSink& diags);

// Reads a whole file of at most maxBytes; false (and *error set) when it cannot be read, is a
// directory or is larger (it is read in blocks and never past maxBytes + one block).
bool readFileText(const std::string& path, std::string* text, std::string* error,
                  size_t maxBytes = kDefaultMaxSourceBytes);

}  // namespace hfc
