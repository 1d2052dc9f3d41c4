// Models and scenes of assets/ for the backend suites: the path of an asset, a compiled model
// (a failure to compile fails the test with the diagnostics), a model's scene file at a size.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "hfc/compile.h"
#include "render/scene.h"
#include "render/scene_file.h"

namespace frep::test {

inline std::string assetPath(const std::string& rel) {
  return std::string(FREP_ASSETS_DIR) + "/" + rel;
}

// Compiles assets/<rel>; false (with the diagnostics in *error) on failure.
inline bool compileAsset(const std::string& rel, hfc::Program& out, std::string* error) {
  hfc::CompiledModel m = hfc::compileFile(assetPath(rel));
  if (!m.ok) {
    *error = "cannot compile " + assetPath(rel) + ":\n";
    for (const auto& d : m.diagnostics) *error += hfc::formatDiagnostic(d);
    return false;
  }
  out = m.program;
  return true;
}

// Compiles inline HyperFun source; false (with the diagnostics in *error) on failure.
inline bool compileText(const std::string& source, hfc::Program& out, std::string* error) {
  hfc::CompiledModel m = hfc::compileSource(source, "test.hf");
  if (!m.ok) {
    for (const auto& d : m.diagnostics) *error += hfc::formatDiagnostic(d);
    return false;
  }
  out = m.program;
  return true;
}

// The scene file next to assets/<model> (defaults where there is none), at size x size, with
// the benchmark's parameter for metamorphosis when the file gives none.
inline Scene sceneFor(const std::string& model, int size) {
  Scene s;
  const std::string file = findSceneFor(assetPath(model));
  if (!file.empty()) s = loadSceneFile(file);
  if (model == "models/metamorphosis.hf" && s.params.empty()) s.params = {0.5};
  s.modelPath = assetPath(model);
  s.width = s.height = size;
  return s;
}

}  // namespace frep::test
