// Shared by tests/cpu_methods and tests/cpu_secondary: compile an assets model, load a scene
// file, render it on the CPU backend.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "cpu/cpu_renderer.h"
#include "hfc/compile.h"
#include "render/scene_file.h"

namespace frep::cpu::test {

inline std::string assetPath(const std::string& rel) {
  return std::string(FREP_ASSETS_DIR) + "/" + rel;
}

// Compiles assets/<model>; ok false (with the diagnostics in *error) on failure.
inline bool compileAsset(const std::string& model, hfc::Program& out, std::string* error) {
  hfc::CompiledModel m = hfc::compileFile(assetPath(model));
  if (!m.ok) {
    for (const auto& d : m.diagnostics) *error += hfc::formatDiagnostic(d);
    return false;
  }
  out = m.program;
  return true;
}

inline Frame renderWith(const hfc::Program& p, const Scene& s, bool reference,
                        RenderInfo* infoOut = nullptr) {
  CpuOptions o;
  o.reference = reference;
  auto r = makeCpuRenderer(p, o);
  RenderInfo info;
  Frame f = r->render(s, info);
  if (infoOut) *infoOut = info;
  return f;
}

}  // namespace frep::cpu::test
