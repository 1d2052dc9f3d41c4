// The .vm front end (vm_parser.h): a line scanner with columns for diagnostics, an id table
// from `_ID` to IR values, and the negation / 2-D slab at the end.
#include "hfc/front/vm_parser.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace hfc {

namespace {

struct Word {
  std::string_view text;
  int col = 0;  // 1-based
};

std::vector<Word> splitWords(std::string_view line) {
  std::vector<Word> w;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i >= line.size()) break;
    size_t b = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    w.push_back({line.substr(b, i - b), static_cast<int>(b) + 1});
  }
  return w;
}

struct OpSpec {
  enum Kind { VarX, VarY, VarZ, Const, Unary, Binary } kind;
  Op op = Op::Const;
};

bool lookupOp(std::string_view name, OpSpec& s) {
  static const std::unordered_map<std::string_view, OpSpec> table = {
      {"var-x", {OpSpec::VarX}},           {"var-y", {OpSpec::VarY}},
      {"var-z", {OpSpec::VarZ}},           {"const", {OpSpec::Const}},
      {"add", {OpSpec::Binary, Op::Add}},  {"sub", {OpSpec::Binary, Op::Sub}},
      {"mul", {OpSpec::Binary, Op::Mul}},  {"div", {OpSpec::Binary, Op::Div}},
      {"min", {OpSpec::Binary, Op::Min}},  {"max", {OpSpec::Binary, Op::Max}},
      {"neg", {OpSpec::Unary, Op::Neg}},   {"square", {OpSpec::Unary, Op::Square}},
      {"sqrt", {OpSpec::Unary, Op::Sqrt}}, {"abs", {OpSpec::Unary, Op::Abs}},
      {"exp", {OpSpec::Unary, Op::Exp}},   {"ln", {OpSpec::Unary, Op::Log}},
      {"sin", {OpSpec::Unary, Op::Sin}},   {"cos", {OpSpec::Unary, Op::Cos}},
  };
  auto it = table.find(name);
  if (it == table.end()) return false;
  s = it->second;
  return true;
}

// 'text', quoted for a message.
std::string quoted(std::string_view t) {
  std::string s;
  s.reserve(t.size() + 2);
  s += '\'';
  s.append(t);
  s += '\'';
  return s;
}

bool parseNumber(std::string_view t, double& v) {
  std::string s(t);
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size() && std::isfinite(v);
}

}  // namespace

bool isVmPath(const std::string& path) {
  return path.size() > 3 && path.compare(path.size() - 3, 3, ".vm") == 0;
}

bool lowerVm(const SourceText& src, DiagSink& diags, Program& out, VmInfo* info,
             const VmOptions& opts) {
  out = Program{};
  out.file = src.fileName();
  std::string stem = src.fileName();
  if (size_t slash = stem.find_last_of('/'); slash != std::string::npos) stem.erase(0, slash + 1);
  if (isVmPath(stem)) stem.resize(stem.size() - 3);
  out.objectName = stem.empty() ? "vm" : stem;
  out.xDim = 3, out.aDim = 1, out.sDim = 1;
  Builder b(out);
  const int sSlot = b.newSlot("s[1]", SlotRole::S);
  b.store(sSlot, b.constant(0.0));
  out.attrSlots.push_back(sSlot);

  std::unordered_map<std::string, ValueId> ids;
  ValueId last = kNoValue;
  bool usesZ = false;
  int ops = 0, lastLine = 0;
  const int errorsBefore = diags.errorCount();
  for (int ln = 1; ln <= src.lineCount(); ++ln) {
    const std::vector<Word> w = splitWords(src.line(ln));
    if (w.empty() || w[0].text[0] == '#') continue;
    const Word& id = w[0];
    if (id.text[0] != '_' || id.text.size() < 2) {
      diags.error({ln, id.col}, "expected an op id such as _1f, found " + quoted(id.text));
      continue;
    }
    if (w.size() < 2) {
      diags.error({ln, id.col + static_cast<int>(id.text.size())},
                  "expected an opcode after " + quoted(id.text));
      continue;
    }
    OpSpec spec;
    if (!lookupOp(w[1].text, spec)) {
      diags.error({ln, w[1].col}, "unknown opcode " + quoted(w[1].text));
      continue;
    }
    const int want = spec.kind == OpSpec::Binary                                ? 2
                     : spec.kind == OpSpec::Unary || spec.kind == OpSpec::Const ? 1
                                                                                : 0;
    const int have = static_cast<int>(w.size()) - 2;
    if (have != want) {
      const int col =
          have > want ? w[2 + want].col : w.back().col + static_cast<int>(w.back().text.size());
      diags.error({ln, col}, quoted(w[1].text) + " takes " + std::to_string(want) +
                                 " operand(s), found " + std::to_string(have));
      continue;
    }
    b.setLoc({ln, id.col});
    ValueId v = kNoValue;
    bool bad = false;
    auto operand = [&](const Word& a) {
      auto it = ids.find(std::string(a.text));
      if (it == ids.end()) {
        diags.error({ln, a.col}, quoted(a.text) + " is not defined before this line");
        bad = true;
        return kNoValue;
      }
      return it->second;
    };
    switch (spec.kind) {
      case OpSpec::VarX: v = b.input(0); break;
      case OpSpec::VarY: v = b.input(1); break;
      case OpSpec::VarZ:
        v = b.input(2);
        usesZ = true;
        break;
      case OpSpec::Const: {
        double c = 0;
        if (!parseNumber(w[2].text, c)) {
          diags.error({ln, w[2].col}, "expected a number, found " + quoted(w[2].text));
          bad = true;
        } else {
          v = b.constant(c);
        }
        break;
      }
      case OpSpec::Unary: {
        ValueId a = operand(w[2]);
        if (!bad) v = b.unary(spec.op, a);
        break;
      }
      case OpSpec::Binary: {
        ValueId a = operand(w[2]), c = operand(w[3]);
        if (!bad) v = b.binary(spec.op, a, c);
        break;
      }
    }
    if (bad) continue;
    if (!ids.emplace(std::string(id.text), v).second) {
      diags.error({ln, id.col}, quoted(id.text) + " is defined twice");
      continue;
    }
    last = v;
    lastLine = ln;
    ++ops;
  }
  if (diags.errorCount() > errorsBefore) return false;
  if (last == kNoValue) {
    diags.error({}, "the file defines no op");
    return false;
  }
  b.setLoc({lastLine, 1});
  ValueId f = b.neg(last);  // SDF (negative inside) -> HyperFun (f >= 0 inside)
  if (!usesZ) {
    // 2-D: the shape times the slab |z| <= h (min keeps the distance-like field)
    ValueId slab = b.sub(b.constant(opts.slabHalfThickness), b.unary(Op::Abs, b.input(2)));
    f = b.binary(Op::Min, f, slab);
  }
  out.result = f;
  if (info) {
    info->ops = ops;
    info->twoD = !usesZ;
  }
  return true;
}

}  // namespace hfc
