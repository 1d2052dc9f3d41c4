// ffmpeg lookup and invocation (fork and exec, no shell: the paths are passed as they are).
// ffmpeg writes a temporary file beside the video, renamed onto it when ffmpeg succeeds.
#include "app/animate_video.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "app/app_error.h"

namespace frep {

namespace {

std::string findOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    std::filesystem::path p = std::filesystem::path(dir) / name;
    if (access(p.c_str(), X_OK) == 0) return p.string();
  }
  return "";
}

}  // namespace

bool ffmpegAvailable() { return !findOnPath("ffmpeg").empty(); }

std::string ffmpegMissingMessage() {
  return "--video needs ffmpeg, which is not installed (on PATH); install it (Debian: "
         "apt-get install ffmpeg) or leave --video out and assemble the frames yourself";
}

void assembleVideo(const std::string& dir, const std::string& pattern, double fps,
                   const std::string& video) {
  const std::string ffmpeg = findOnPath("ffmpeg");
  if (ffmpeg.empty()) throw AppError(ffmpegMissingMessage());
  const std::filesystem::path target(video);
  const std::filesystem::path temp =
      target.parent_path() /
      (target.stem().string() + ".part" + std::to_string(getpid()) + target.extension().string());
  std::vector<std::string> args{ffmpeg,       "-y",
                                "-loglevel",  "error",
                                "-framerate", std::to_string(fps),
                                "-i",         (std::filesystem::path(dir) / pattern).string(),
                                "-pix_fmt",   "yuv420p",
                                temp.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw AppError("--video: cannot start ffmpeg");
  if (pid == 0) {
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  std::error_code ec;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(temp, ec);
    throw AppError("--video: ffmpeg failed making '" + video + "' from " + dir + "/" + pattern);
  }
  std::filesystem::rename(temp, target, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    throw AppError("--video: cannot write '" + video + "'");
  }
}

}  // namespace frep
