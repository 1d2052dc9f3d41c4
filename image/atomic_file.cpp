// AtomicFile: temporary name ".<name>.<pid>-<n>.tmp<ext>" beside the target.
#include "image/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <system_error>

#include "image/image_io.h"

namespace frep {

namespace fs = std::filesystem;

AtomicFile::AtomicFile(const std::string& target) : target_(target) {
  static std::atomic<int> counter{0};
  fs::path t(target);
  if (t.filename().empty()) throw ImageError(target + ": not a file name");
  std::string name(".");  // built by appends: gcc 12 warns falsely on "." + std::string
  name.append(t.stem().string()).append(".").append(std::to_string(getpid()));
  name.append("-").append(std::to_string(counter++)).append(".tmp").append(t.extension().string());
  temp_ = (t.parent_path() / name).string();
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void AtomicFile::commit() {
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) throw ImageError(target_ + ": cannot write: " + ec.message());
  committed_ = true;
}

}  // namespace frep
