// Whole-or-nothing output files: write to a temporary name in the same folder (same file
// system, same extension so format detection still works), then rename over the target.
#pragma once

#include <string>

namespace frep {

class AtomicFile {
 public:
  explicit AtomicFile(const std::string& target);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& tempPath() const { return temp_; }
  // Renames the temporary file onto the target; throws ImageError on failure.
  void commit();

 private:
  std::string target_, temp_;
  bool committed_ = false;
};

}  // namespace frep
