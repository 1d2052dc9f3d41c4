// Polling the watched files and the reload thread.
#include "viewer/model_watcher.h"

#include <chrono>
#include <system_error>

namespace frep::viewer {

ModelWatcher::ModelWatcher(ModelLoader loader, std::vector<std::string> paths,
                           std::string scenePath)
    : loader_(std::move(loader)), paths_(std::move(paths)), scenePath_(std::move(scenePath)) {
  for (const std::string& p : paths_) stamps_.push_back(stamp(p));
}

ModelWatcher::~ModelWatcher() {
  if (thread_.joinable()) thread_.join();
}

ModelWatcher::Stamp ModelWatcher::stamp(const std::string& path) {
  Stamp s;
  std::error_code ec;
  s.time = std::filesystem::last_write_time(path, ec);
  if (ec) return s;
  s.size = std::filesystem::file_size(path, ec);
  s.exists = !ec;
  return s;
}

void ModelWatcher::poll() {
  const auto now = std::chrono::steady_clock::now();
  if (now - lastPoll_ < std::chrono::milliseconds(100) || running_) return;
  lastPoll_ = now;
  bool changed = false, sceneChanged = false;
  for (size_t i = 0; i < paths_.size(); ++i) {
    Stamp s = stamp(paths_[i]);
    if (s == stamps_[i]) continue;
    stamps_[i] = s;
    changed = true;
    if (paths_[i] == scenePath_) sceneChanged = true;
  }
  if (!changed) return;
  if (thread_.joinable()) thread_.join();
  running_ = true;
  sceneChanged_ = sceneChanged;
  thread_ = std::thread([this] {
    ReloadResult r;
    r.sceneChanged = sceneChanged_;
    try {
      r.model = loader_();
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    {
      std::lock_guard<std::mutex> l(mutex_);
      done_ = std::move(r);
    }
    ++finished_;
    running_ = false;
  });
}

std::optional<ReloadResult> ModelWatcher::take() {
  std::lock_guard<std::mutex> l(mutex_);
  std::optional<ReloadResult> r = std::move(done_);
  done_.reset();
  return r;
}

}  // namespace frep::viewer
