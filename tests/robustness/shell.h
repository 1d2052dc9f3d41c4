// Running a shell command from a test: its exit status and its output (stdout and stderr
// together), and quoting a path for the command line.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <string>

namespace frep::test {

struct CmdResult {
  int rc = -1;      // exit status; 128 + N when killed by signal N
  std::string out;  // stdout and stderr together
};

inline CmdResult sh(const std::string& cmd) {
  CmdResult r;
  FILE* p = popen(("( " + cmd + " ) 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

// The path in single quotes (the tests' paths hold no quote).
inline std::string q(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

}  // namespace frep::test
