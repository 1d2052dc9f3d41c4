// Runs a parsed script against the viewer, one step per UI frame, from the first frame on
// screen: moves and settings take a frame each; wait, wait-reload, screenshot and bench hold the
// script (not the UI) until done. The script's end quits the viewer.
#pragma once

#include "viewer/model_watcher.h"
#include "viewer/script.h"
#include "viewer/view_session.h"

namespace frep::viewer {

class ScriptRunner {
 public:
  enum class Status { Running, Quit, Failed };
  explicit ScriptRunner(const Script* script) : script_(script) {}
  // Failed: a line could not be carried out (reported as file:line: on stderr).
  Status step(ViewerSession& session, const ModelWatcher& watcher);

 private:
  const Script* script_;
  size_t next_ = 0;
  bool started_ = false;  // the current command has begun (waits)
  long count_ = 0;
  Clock::time_point deadline_{};
};

}  // namespace frep::viewer
