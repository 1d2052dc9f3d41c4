// Scripted sessions (`frep view --script FILE`): one command a line, `#` comments. The whole
// file is checked before the window opens; a bad line is a ScriptError "file:line: message".
//   orbit DEG_X DEG_Y | pan DX DY | zoom FACTOR | set KEY VALUE | time T | wait N
//   wait-reload SECONDS | screenshot PATH | save-scene PATH | bench N | compare off|side|diff
//   quit
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace frep::viewer {

struct ScriptError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class ScriptOp {
  Orbit,
  Pan,
  Zoom,
  Set,
  Time,
  Wait,
  WaitReload,
  Screenshot,
  SaveScene,
  Bench,
  Compare,
  Quit
};

struct ScriptCommand {
  ScriptOp op;
  int line = 0;
  double a = 0, b = 0;     // orbit/pan: both; zoom, time, wait-reload: a; wait, bench: a (count);
                           // compare: a = 0 off, 1 side by side, 2 diff
  std::string key, value;  // set: key and value; screenshot, save-scene: value is the path
};

struct Script {
  std::string file;
  std::vector<ScriptCommand> commands;
};

// Parses script text (fileName for the messages). `set` lines are checked against the scene
// file's keys and values. Throws ScriptError.
Script parseScript(const std::string& text, const std::string& fileName);
Script loadScript(const std::string& path);

}  // namespace frep::viewer
