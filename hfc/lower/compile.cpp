// compile.h: source -> tokens -> AST -> (selected object) IR -> verified, optimised IR.
#include "hfc/compile.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "hfc/front/lexer.h"
#include "hfc/front/vm_parser.h"
#include "hfc/lib/library.h"
#include "hfc/lower/front_end.h"
#include "hfc/lower/lower.h"
#include "hfc/passes/passes.h"

namespace hfc {

FunctionSignatures libraryFunctionSignatures() {
  return [](std::string_view name, std::vector<ArgKind>* params) {
    const LibFunction* f = findLibFunction(name);
    if (!f) return false;
    if (params) *params = f->params;
    return true;
  };
}

FrontEndResult runFrontEnd(const std::string& sourceText, const std::string& fileName) {
  FrontEndResult r;
  r.source = std::make_unique<SourceText>(sourceText, fileName);
  r.diags = std::make_unique<DiagSink>(*r.source);
  FunctionSignatures sig = libraryFunctionSignatures();
  IsFunctionName isFn = [&sig](std::string_view n) { return sig(n, nullptr); };
  r.tokens = lexSource(*r.source, *r.diags, isFn);
  r.module = parseModule(r.tokens, *r.diags, sig);
  r.diags->sortByPosition();
  return r;
}

int selectObjectOrReport(const Module& m, const std::string& requested, DiagSink& diags) {
  int sel = m.selectObject(requested);
  if (sel >= 0) return sel;
  if (m.objects.empty()) {
    if (!diags.hasErrors()) diags.error({}, "the file defines no object");
    return -1;
  }
  std::string names;
  for (const ObjectDecl& o : m.objects) names += (names.empty() ? "" : ", ") + o.name;
  diags.error({}, "no object named '" + requested + "' in the file (objects: " + names + ")");
  return -1;
}

bool readFileText(const std::string& path, std::string* text, std::string* error, size_t maxBytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    *error = "'" + path + "' is a directory, not a model file";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = "cannot open file '" + path + "'";
    return false;
  }
  // Read in blocks up to one byte past the limit, so that an endless or huge input
  // (/dev/zero, a runaway generator) stops at the limit instead of filling the memory.
  text->clear();
  char block[1 << 16];
  while (in) {
    in.read(block, sizeof block);
    text->append(block, static_cast<size_t>(in.gcount()));
    if (text->size() > maxBytes) {
      *error = "'" + path + "' is larger than the limit of " + std::to_string(maxBytes >> 20) +
               " MiB for a model file";
      text->clear();
      return false;
    }
  }
  if (in.bad()) {
    *error = "cannot read file '" + path + "'";
    return false;
  }
  return true;
}

// A .vm model (vm_parser.h): its own front end, then the same checks and passes.
static CompiledModel compileVmSource(const std::string& source, const std::string& fileName,
                                     const CompileOptions& opts) {
  CompiledModel out;
  SourceText src(source, fileName);
  DiagSink diags(src);
  if (lowerVm(src, diags, out.program)) {
    std::string bad = verifyProgram(out.program);
    if (!bad.empty()) diags.error({}, "internal compiler error (vm lowering): " + bad);
    if (bad.empty() && opts.optimize) optimize(out.program);
  }
  out.ok = !diags.hasErrors();
  out.diagnostics = diags.take();
  return out;
}

CompiledModel compileSource(const std::string& source, const std::string& fileName,
                            const CompileOptions& opts) {
  CompiledModel out;
  if (isVmPath(fileName)) return compileVmSource(source, fileName, opts);
  FrontEndResult fe = runFrontEnd(source, fileName);
  DiagSink& diags = *fe.diags;
  out.program.file = fileName;
  if (!diags.hasErrors()) {
    int sel = selectObjectOrReport(fe.module, opts.objectName, diags);
    if (sel >= 0) {
      LowerOptions lo;
      lo.loopCap = opts.loopCap;
      if (lowerObject(fe.module, sel, out.program, diags, lo)) {
        std::string bad = verifyProgram(out.program);
        if (!bad.empty()) diags.error({}, "internal compiler error (lowering): " + bad);
        if (bad.empty() && opts.optimize) {
          optimize(out.program);
          bad = verifyProgram(out.program);
          if (!bad.empty()) diags.error({}, "internal compiler error (optimisation): " + bad);
        }
      }
    }
  }
  out.ok = !diags.hasErrors();
  out.diagnostics = diags.take();
  return out;
}

CompiledModel compileFile(const std::string& path, const CompileOptions& opts) {
  std::string text, error;
  if (!readFileText(path, &text, &error, opts.maxSourceBytes)) {
    CompiledModel out;
    Diagnostic d;
    d.file = path;
    d.message = error;
    out.diagnostics.push_back(d);
    return out;
  }
  return compileSource(text, path, opts);
}

}  // namespace hfc
