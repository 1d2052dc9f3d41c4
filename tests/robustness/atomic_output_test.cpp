// Output files are whole or absent: a PNG or EXR write that runs out of room fails and keeps
// the file that was there; a stopping signal during a write removes the temporary; a
// temporary left by a killed process is cleared by the next write of the same target.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "image/atomic_file.h"
#include "image/image_io.h"

namespace frep {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& name) {
  fs::path d = fs::path(testing::TempDir()) / ("frep_atomic_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A frame of noise-like colour, so that its PNG does not compress to a few bytes.
Frame noisyFrame(int w, int h) {
  Frame f;
  f.resize(w, h);
  unsigned s = 12345;
  for (float& c : f.color) {
    s = s * 1103515245u + 12345u;
    c = static_cast<float>((s >> 16) & 255) / 255.0f;
  }
  return f;
}

std::string bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

size_t filesIn(const fs::path& d) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(d), fs::directory_iterator()));
}

// Runs `write` in a child whose files may not grow past `limit` bytes (a full disk as the
// writer sees it: writes fail with EFBIG once it is reached). The child exits 0 when the write
// threw ImageError, 1 when it claimed success, 2 on any other outcome.
template <class F>
int writeWithFileSizeLimit(rlim_t limit, F write) {
  pid_t pid = fork();
  if (pid == 0) {
    signal(SIGXFSZ, SIG_IGN);
    struct rlimit rl {
      limit, limit
    };
    setrlimit(RLIMIT_FSIZE, &rl);
    try {
      write();
      _exit(1);
    } catch (const ImageError&) {
      _exit(0);
    } catch (...) {
      _exit(2);
    }
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(AtomicOutput, PngOnAFullDiskFailsAndKeepsTheOldFile) {
  fs::path d = tempDir("png_full");
  std::string path = (d / "out.png").string();
  writePng(noisyFrame(32, 32), path);
  const std::string before = bytesOf(path);
  ASSERT_GT(before.size(), 1000u);
  EXPECT_EQ(writeWithFileSizeLimit(4096, [&] { writePng(noisyFrame(128, 128), path); }), 0)
      << "a PNG write past the file-size limit must throw ImageError";
  EXPECT_EQ(bytesOf(path), before) << "the old PNG must survive a failed write";
  EXPECT_EQ(filesIn(d), 1u) << "no temporary file may be left";
}

TEST(AtomicOutput, ExrOnAFullDiskFailsAndKeepsTheOldFile) {
  fs::path d = tempDir("exr_full");
  std::string path = (d / "out.exr").string();
  writeExr(noisyFrame(16, 16), path);
  const std::string before = bytesOf(path);
  EXPECT_EQ(writeWithFileSizeLimit(4096, [&] { writeExr(noisyFrame(256, 256), path); }), 0);
  EXPECT_EQ(bytesOf(path), before);
  EXPECT_EQ(filesIn(d), 1u);
}

TEST(AtomicOutput, WriteAllReportsTheTargetAndTheReason) {
  fs::path d = tempDir("reason");
  std::string path = (d / "x.png").string();
  pid_t pid = fork();
  if (pid == 0) {
    signal(SIGXFSZ, SIG_IGN);
    struct rlimit rl {
      100, 100
    };
    setrlimit(RLIMIT_FSIZE, &rl);
    std::string bytes(1000, 'x');
    try {
      AtomicFile f(path);
      f.writeAll(bytes.data(), bytes.size());
      _exit(1);
    } catch (const ImageError& e) {
      std::string m = e.what();
      _exit(m.find(path + ": cannot write") == 0 && m.find("too large") != std::string::npos ? 0
                                                                                             : 3);
    }
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

TEST(AtomicOutput, StoppingSignalsRemoveTheTemporary) {
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
    fs::path d = tempDir("signal" + std::to_string(sig));
    std::string path = (d / "big.exr").string();
    pid_t pid = fork();
    if (pid == 0) {
      AtomicFile f(path);
      std::string bytes(1 << 20, 'x');
      f.writeAll(bytes.data(), bytes.size());
      raise(sig);  // stopped in the middle: written, not yet renamed
      _exit(0);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "signal " << sig;
    EXPECT_EQ(filesIn(d), 0u) << "signal " << sig << " left a temporary";
  }
}

TEST(AtomicOutput, TemporaryOfAKilledRunIsClearedAndALiveOneKept) {
  fs::path d = tempDir("stale");
  pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  fs::path stale = d / (".out." + std::to_string(dead) + "-0.tmp.png");
  fs::path live = d / ".out.1-0.tmp.png";  // pid 1 always runs
  fs::path other = d / ".other.99999999-0.tmp.png";
  for (const fs::path& p : {stale, live, other}) std::ofstream(p) << "partial";
  writePng(noisyFrame(8, 8), (d / "out.png").string());
  EXPECT_FALSE(fs::exists(stale)) << "a dead writer's temporary must be removed";
  EXPECT_TRUE(fs::exists(live)) << "a running writer's temporary must be kept";
  EXPECT_TRUE(fs::exists(other)) << "another target's temporary is not ours to remove";
  Image img = readImage((d / "out.png").string());
  EXPECT_EQ(img.width, 8);
}

}  // namespace
}  // namespace frep
