// Scene files: `key = value` lines with `#` comments, parsed into a frep::Scene whose every
// field keeps its default unless a line sets it. The format is documented in
// docs/scene_format.md; the command line's --size/--method/--param reuse the same setters.
#pragma once

#include <stdexcept>
#include <string>

#include "render/scene.h"

namespace frep {

// A scene-file error; what() is complete: "file:line: message".
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The largest |coordinate| a scene point (camera.eye, camera.target, box corners, lights) may
// have: rays start near these points, in single precision, and the CPU backend's Embree
// rejects ray origins past about 1.8e18; a margin keeps box sizes and products finite.
constexpr double kMaxSceneCoordinate = 1e12;
// The largest |coordinate| of the eye the renderers build (the automatic camera stands back
// from the box by its size over sin(fov/2)).
constexpr double kMaxCameraDistance = 1e15;

// Applies one `key = value` setting to the scene. `baseDir` resolves relative paths
// (environment). Throws std::invalid_argument with a message without location on an unknown
// key or a bad value. A bare key (value empty) is allowed only for flags such as `shadows`.
void applySceneSetting(Scene& scene, const std::string& key, const std::string& value,
                       const std::string& baseDir = "");

// Checks what single settings cannot (box.min < box.max, camera up not along the view), and
// that every point and the camera the renderers build lie within the limits above (for
// scenes not read from a file too); throws std::invalid_argument.
void checkScene(const Scene& scene);

// Parses scene text on top of `base`. fileName is used in messages. Throws SceneError.
Scene parseScene(const std::string& text, const std::string& fileName, Scene base = {});

// The largest scene file loadSceneFile reads: 16 MiB.
constexpr size_t kMaxSceneFileBytes = size_t{16} << 20;

// Reads and parses a scene file (SceneError also when it cannot be read, is a directory or
// is larger than kMaxSceneFileBytes).
Scene loadSceneFile(const std::string& path, Scene base = {});

// "FILE:LINE" of the last line of the scene file that sets `key` (FILE alone when none does
// or the file cannot be read; "" for no file): where a later error about that setting, such
// as an unreadable environment map, is reported.
std::string settingLocation(const std::string& scenePath, const std::string& key);

// The scene file used for MODEL.hf when --scene is not given: DIR/MODEL.scene next to the
// model, else DIR/../scenes/MODEL.scene (the assets/models + assets/scenes layout); "" if none.
std::string findSceneFor(const std::string& modelPath);

// Value parsers shared with the command line (throw std::invalid_argument).
// parseMethodName: hfc::parseRayMethod, an unknown name thrown as std::invalid_argument.
Method parseMethodName(const std::string& s);
void parseSize(const std::string& s, int& width, int& height);

}  // namespace frep
