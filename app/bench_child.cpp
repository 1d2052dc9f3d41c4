// runChild: fork, exec with the output redirected, and a polling wait that kills the child's
// process group once the time limit has passed.
#include "app/bench_child.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

namespace frep {

ChildResult runChild(const std::vector<std::string>& argv, double timeoutS,
                     const std::string& logPath) {
  ChildResult r;
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  auto start = std::chrono::steady_clock::now();
  pid_t pid = fork();
  if (pid < 0) {
    r.output = std::string("fork: ") + std::strerror(errno);
    return r;
  }
  if (pid == 0) {
    setpgid(0, 0);
    int fd = open(logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    execvp(args[0], args.data());
    std::fprintf(stderr, "cannot run %s: %s\n", args[0], std::strerror(errno));
    _exit(127);
  }
  setpgid(pid, pid);  // also here, so the group exists before any kill
  int status = 0;
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  for (;;) {
    pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) break;
    if (elapsed() > timeoutS) {
      kill(-pid, SIGKILL);
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      r.end = ChildResult::End::TimedOut;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(elapsed() < 1 ? 2 : 20));
  }
  r.wallS = elapsed();
  if (r.end != ChildResult::End::TimedOut) {
    if (WIFEXITED(status)) {
      r.end = ChildResult::End::Exited;
      r.code = WEXITSTATUS(status);
    } else if (WIFSIGNALED(status)) {
      r.end = ChildResult::End::Signalled;
      r.code = WTERMSIG(status);
    }
  }
  std::ifstream log(logPath, std::ios::binary);
  std::ostringstream text;
  text << log.rdbuf();
  r.output = text.str();
  return r;
}

std::string describeEnd(const ChildResult& r) {
  switch (r.end) {
    case ChildResult::End::Exited: return r.code == 0 ? "ok" : "exit " + std::to_string(r.code);
    case ChildResult::End::Signalled: {
      const char* name = sigabbrev_np(r.code);
      return "signal " + std::to_string(r.code) + (name ? std::string(" (SIG") + name + ")" : "");
    }
    case ChildResult::End::TimedOut: return "timeout";
    case ChildResult::End::NotStarted: return "not started";
  }
  return "?";
}

std::string selfExecutable() {
  char b[4096];
  ssize_t n = readlink("/proc/self/exe", b, sizeof b - 1);
  return n > 0 ? std::string(b, static_cast<size_t>(n)) : std::string("frep");
}

}  // namespace frep
