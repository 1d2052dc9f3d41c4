// Live reload: the model and scene files are polled for changes (time and size), and a change
// recompiles them on a thread of its own, so the UI keeps drawing; the result (the new model,
// or the error with its diagnostics) is picked up by the UI when ready.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "hfc/ir/ir.h"
#include "render/auto_frame.h"
#include "render/scene.h"

namespace frep::viewer {

// A compiled model and its scene, as `frep render` would use them.
struct LoadedModel {
  Scene scene;
  hfc::Program program;
  std::string modelPath, scenePath;
  Framing framing;      // found: the scene's box is the framed one
  bool framed = false;  // the scene has the auto camera and was framed
};

// Loads (compiles) the model; throws std::exception with the complete message, the
// diagnostics already printed to stderr.
using ModelLoader = std::function<LoadedModel()>;

struct ReloadResult {
  std::optional<LoadedModel> model;  // empty: the reload failed
  std::string error;
  bool sceneChanged = false;  // the scene file changed (not only the model)
};

class ModelWatcher {
 public:
  ModelWatcher(ModelLoader loader, std::vector<std::string> paths, std::string scenePath);
  ~ModelWatcher();

  // Polls the files (cheap: a stat each, at most every 100 ms); a change starts a reload.
  void poll();
  bool reloading() const { return running_; }
  // A finished reload, once.
  std::optional<ReloadResult> take();
  long reloadsFinished() const { return finished_; }

 private:
  struct Stamp {
    std::filesystem::file_time_type time{};
    std::uintmax_t size = 0;
    bool exists = false;
    bool operator==(const Stamp&) const = default;
  };
  static Stamp stamp(const std::string& path);

  ModelLoader loader_;
  std::vector<std::string> paths_;
  std::string scenePath_;
  std::vector<Stamp> stamps_;
  std::chrono::steady_clock::time_point lastPoll_{};
  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<long> finished_{0};
  std::mutex mutex_;
  std::optional<ReloadResult> done_;
  bool sceneChanged_ = false;
};

}  // namespace frep::viewer
