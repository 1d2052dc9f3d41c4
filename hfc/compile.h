// The compiler's front door: read a .hf file (or text), select the object, lower it to IR
// and run the optimisation passes. Everything downstream (evaluators, GLSL, renderers)
// starts from a CompiledModel.
#pragma once

#include <string>
#include <vector>

#include "hfc/front/diagnostics.h"
#include "hfc/ir/ir.h"

namespace hfc {

// The largest model file compileFile reads by default: 16 MiB.
constexpr size_t kDefaultMaxSourceBytes = size_t{16} << 20;

struct CompileOptions {
  std::string objectName;         // --object; empty = "my_model", else the first object
  int loopCap = kDefaultLoopCap;  // while-loop iteration cap
  bool optimize = true;           // run the passes of passes.h
  size_t maxSourceBytes = kDefaultMaxSourceBytes;  // compileFile refuses a larger file
};

struct CompiledModel {
  Program program;                      // optimised IR of the selected object
  std::vector<Diagnostic> diagnostics;  // warnings (and errors when !ok)
  bool ok = false;
};

CompiledModel compileFile(const std::string& path, const CompileOptions& opts = {});
CompiledModel compileSource(const std::string& source, const std::string& fileName,
                            const CompileOptions& opts = {});

}  // namespace hfc
