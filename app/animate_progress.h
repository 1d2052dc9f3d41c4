// Progress of `frep animate` on stderr: frames done out of those to render, frames per second
// and the time left. On a terminal one bar redrawn in place; otherwise (a log, a farm worker)
// one plain line per frame.
#pragma once

#include <chrono>
#include <string>

namespace frep {

class AnimateProgress {
 public:
  // total: the frames this run renders; bar: draw a bar (stderr is a terminal).
  AnimateProgress(int total, bool bar);
  // One more frame done, written to `file`.
  void frameDone(int frame, const std::string& file);
  // Ends the bar's line.
  void finish();
  double seconds() const;  // since construction

 private:
  int total_, done_ = 0;
  bool bar_;
  std::chrono::steady_clock::time_point start_;
};

// Whether stderr is a terminal.
bool stderrIsTerminal();

}  // namespace frep
