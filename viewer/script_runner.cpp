// The script commands carried out on the session.
#include "viewer/script_runner.h"

#include <iostream>
#include <stdexcept>

namespace frep::viewer {

ScriptRunner::Status ScriptRunner::step(ViewerSession& s, const ModelWatcher& watcher) {
  if (!script_) return Status::Running;
  if (next_ >= script_->commands.size()) return Status::Quit;
  // A script acts on a view on screen (or on the failure to show one).
  if (s.hud().frames == 0 && s.hud().error.empty()) return Status::Running;
  const ScriptCommand& c = script_->commands[next_];
  const std::string where = script_->file + ":" + std::to_string(c.line) + ": ";
  auto done = [&] {
    ++next_;
    started_ = false;
    return Status::Running;
  };
  try {
    switch (c.op) {
      case ScriptOp::Orbit:
        s.orbit(static_cast<float>(c.a), static_cast<float>(c.b));
        return done();
      case ScriptOp::Pan: s.pan(static_cast<float>(c.a), static_cast<float>(c.b)); return done();
      case ScriptOp::Zoom: s.zoom(static_cast<float>(c.a)); return done();
      case ScriptOp::Set: s.set(c.key, c.value); return done();
      case ScriptOp::Time: s.setTime(c.a); return done();
      case ScriptOp::Wait:
        if (!started_) started_ = true, count_ = 0;
        return ++count_ > c.a ? done() : Status::Running;
      case ScriptOp::WaitReload:
        if (!started_) {
          started_ = true;
          count_ = watcher.reloadsFinished();
          deadline_ = Clock::now() + std::chrono::milliseconds(static_cast<long>(1000 * c.a));
        }
        if (watcher.reloadsFinished() > count_) return done();
        if (Clock::now() > deadline_) {
          std::cerr << where << "wait-reload: no change finished within " << c.a << " s\n";
          return done();
        }
        return Status::Running;
      case ScriptOp::Screenshot:
        if (!started_) {
          started_ = true;
          s.requestScreenshot(c.value);
        }
        return s.screenshotPending() ? Status::Running : done();
      case ScriptOp::SaveScene: s.saveScene(c.value); return done();
      case ScriptOp::Bench:
        if (!started_) {
          started_ = true;
          s.startBench(static_cast<int>(c.a));
        }
        return s.benchDone() ? done() : Status::Running;
      case ScriptOp::Compare:
        if (!s.canCompare()) throw std::runtime_error("compare: no other backend to compare with");
        s.setCompareMode(static_cast<int>(c.a));
        return done();
      case ScriptOp::Quit: return Status::Quit;
    }
  } catch (const std::exception& e) {
    std::cerr << where << e.what() << "\n";
    return Status::Failed;
  }
  return Status::Running;
}

}  // namespace frep::viewer
