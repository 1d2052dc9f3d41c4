// Whole-or-nothing output files: write to a temporary name in the same folder (same file
// system, same extension so format detection still works), then rename over the target.
// A temporary file is removed when the writer fails, when the AtomicFile is destroyed before
// commit(), and when the process is stopped by SIGTERM, SIGINT or SIGHUP while it exists.
// A temporary left by a process killed outright (SIGKILL) carries that process's id; the
// next AtomicFile for the same target removes it once that process is gone.
#pragma once

#include <cstddef>
#include <string>

namespace frep {

class AtomicFile {
 public:
  explicit AtomicFile(const std::string& target);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& tempPath() const { return temp_; }
  // Writes `size` bytes as the temporary file's whole content, checking every write and the
  // close; throws ImageError ("TARGET: cannot write: <reason>") on failure.
  void writeAll(const void* data, size_t size);
  // Renames the temporary file onto the target; throws ImageError on failure.
  void commit();

 private:
  std::string target_, temp_;
  int slot_ = -1;  // the signal handler's entry for temp_
  bool committed_ = false;
};

}  // namespace frep
