// libFuzzer: the scene-file parser. Any text is a scene or a SceneError with file:line,
// never a crash; an accepted scene passes checkScene (the renderers' limits).
#include <string>

#include "render/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  try {
    frep::Scene s = frep::parseScene(text, "fuzz.scene");
    frep::checkScene(s);  // parseScene already checked it: must not throw now
  } catch (const frep::SceneError& e) {
    if (std::string(e.what()).rfind("fuzz.scene:", 0) != 0) __builtin_trap();
  }
  return 0;
}
