// A program run as a child process with a time limit, its output captured in a log file:
// how the stability benchmark keeps a crash, a hang or a runaway case from taking the whole
// run down, and how the charts' Python script is run.
#pragma once

#include <string>
#include <vector>

namespace frep {

struct ChildResult {
  enum class End { Exited, Signalled, TimedOut, NotStarted };
  End end = End::NotStarted;
  int code = 0;  // the exit status (Exited) or the signal (Signalled)
  double wallS = 0;
  std::string output;  // stdout and stderr together, from the log
  bool ok() const { return end == End::Exited && code == 0; }
};

// Runs argv (argv[0] looked up on PATH) with stdout and stderr into logPath, in a process
// group of its own that is killed (SIGKILL) after timeoutS seconds.
ChildResult runChild(const std::vector<std::string>& argv, double timeoutS,
                     const std::string& logPath);

// "ok", "exit 3", "signal 11 (SIGSEGV)", "timeout", "not started".
std::string describeEnd(const ChildResult& r);

// The path of the running program (/proc/self/exe).
std::string selfExecutable();

}  // namespace frep
