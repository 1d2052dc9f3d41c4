// Screenshots and saved views. A screenshot is the full-resolution frame written as a
// multi-layer EXR and as a PNG (each written whole or not at all). A saved view is a scene
// file that `frep render --scene` reproduces exactly: every setting the viewer knows written
// out with float round-trip precision, and the lines of the original scene file and the
// `set` commands whose keys it does not write kept as they were.
#pragma once

#include <string>
#include <vector>

#include "render/frame.h"
#include "render/scene.h"

namespace frep::viewer {

// PATH.exr and PATH.png (an .exr or .png extension of PATH is replaced). Throws ImageError.
// Returns the two paths written.
std::vector<std::string> writeScreenshot(const Frame& frame, const std::string& path);

// The scene as scene-file text. `extraLines` are `key = value` lines for keys the writer does
// not cover; they come first, so the written keys win.
std::string sceneText(const Scene& scene, const std::vector<std::string>& extraLines = {});

// The keys sceneText writes.
bool writtenKey(const std::string& key);

// The `key = value` lines of a scene file (comments dropped) whose keys sceneText does not
// write.
std::vector<std::string> unwrittenLines(const std::string& sceneFileText);

// Writes sceneText atomically. Throws ImageError.
void writeSceneFile(const std::string& path, const std::string& text);

}  // namespace frep::viewer
