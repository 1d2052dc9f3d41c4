// libFuzzer target for the whole front end (lexer, parser, lowering, passes): any input must
// come back as a model or as diagnostics. Build: CXX=clang++ cmake -DHFC_FUZZ=ON ...; run
// build/bin/fuzz_front corpus_dir (seed it with ../shared/conformance/cases/*.hf).
#include <cstddef>
#include <cstdint>
#include <string>

#include "hfc/compile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  hfc::CompileOptions opts;
  opts.loopCap = 100;
  hfc::CompiledModel m = hfc::compileSource(text, "fuzz.hf", opts);
  if (m.ok && !hfc::verifyProgram(m.program).empty()) __builtin_trap();
  for (const hfc::Diagnostic& d : m.diagnostics) (void)hfc::formatDiagnostic(d);
  return 0;
}
