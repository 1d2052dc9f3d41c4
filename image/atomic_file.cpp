// AtomicFile: temporary name ".<name>.<pid>-<n>.tmp<ext>" beside the target, checked writes,
// and removal of the temporary on failure, on the stopping signals, and after a killed run.
#include "image/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <system_error>

#include "image/image_io.h"

namespace frep {

namespace fs = std::filesystem;

namespace {

// The temporary files that exist now, for the signal handler: fixed storage, claimed with an
// atomic flag, so that the handler reads them without allocating or locking.
constexpr int kSlots = 32;
constexpr size_t kPathMax = 4096;
struct Slot {
  std::atomic<int> state{0};  // 0 free, 1 being filled, 2 holds a live temporary
  char path[kPathMax];
};
Slot slots[kSlots];

constexpr int kSignals[] = {SIGTERM, SIGINT, SIGHUP};
struct sigaction previous[3];

void removeTemporariesAndStop(int sig) {
  for (Slot& s : slots)
    if (s.state.load() == 2) unlink(s.path);
  // Re-raise with the action that was there before, so the exit status still tells the
  // signal (or a handler installed before ours still runs).
  for (int i = 0; i < 3; ++i)
    if (kSignals[i] == sig) sigaction(sig, &previous[i], nullptr);
  raise(sig);
}

void installHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int i = 0; i < 3; ++i) {
      struct sigaction now {};
      if (sigaction(kSignals[i], nullptr, &now) != 0) continue;
      // An ignored signal stays ignored; a handler of the program's own is left alone.
      if (now.sa_handler != SIG_DFL || (now.sa_flags & SA_SIGINFO)) continue;
      struct sigaction ours {};
      ours.sa_handler = removeTemporariesAndStop;
      sigemptyset(&ours.sa_mask);
      for (int s : kSignals) sigaddset(&ours.sa_mask, s);
      sigaction(kSignals[i], &ours, &previous[i]);
    }
  });
}

int claimSlot(const std::string& path) {
  if (path.size() >= kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (!slots[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(slots[i].path, path.c_str(), path.size() + 1);
    slots[i].state.store(2);
    return i;
  }
  return -1;  // more than kSlots at once: still removed on failure, only not on a signal
}

void releaseSlot(int i) {
  if (i >= 0) slots[i].state.store(0);
}

// Removes ".<stem>.<pid>-<n>.tmp<ext>" files beside the target whose process no longer runs:
// what a killed writer left. A live process's temporaries (another frep writing the same
// name) are kept.
void removeStaleTemporaries(const fs::path& target) {
  const std::string prefix = "." + target.stem().string() + ".";
  const std::string suffix = ".tmp" + target.extension().string();
  fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    std::string middle = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    size_t dash = middle.find('-');
    if (dash == 0 || dash == std::string::npos || middle.find_first_not_of("0123456789") != dash ||
        middle.find_first_not_of("0123456789", dash + 1) != std::string::npos)
      continue;
    long pid = std::strtol(middle.substr(0, dash).c_str(), nullptr, 10);
    if (pid <= 0 || pid == getpid()) continue;
    if (kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    std::error_code rm;
    fs::remove(it->path(), rm);
  }
}

}  // namespace

AtomicFile::AtomicFile(const std::string& target) : target_(target) {
  static std::atomic<int> counter{0};
  fs::path t(target);
  if (t.filename().empty()) throw ImageError(target + ": not a file name");
  std::string name(".");  // built by appends: gcc 12 warns falsely on "." + std::string
  name.append(t.stem().string()).append(".").append(std::to_string(getpid()));
  name.append("-").append(std::to_string(counter++)).append(".tmp").append(t.extension().string());
  temp_ = (t.parent_path() / name).string();
  removeStaleTemporaries(t);
  installHandlers();
  slot_ = claimSlot(temp_);
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
  releaseSlot(slot_);
}

void AtomicFile::writeAll(const void* data, size_t size) {
  auto fail = [&](const char* what, int err) {
    throw ImageError(target_ + ": cannot write: " + what + ": " + std::strerror(err));
  };
  int fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail("cannot create the temporary file", errno);
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      int err = n < 0 ? errno : ENOSPC;
      ::close(fd);
      fail("write failed", err);
    }
    p += n;
    size -= static_cast<size_t>(n);
  }
  if (::close(fd) != 0) fail("close failed", errno);
}

void AtomicFile::commit() {
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) throw ImageError(target_ + ": cannot write: " + ec.message());
  committed_ = true;
}

}  // namespace frep
