// The progress bar and the plain progress lines of `frep animate`.
#include "app/animate_progress.h"

#include <unistd.h>

#include <cstdio>

namespace frep {

bool stderrIsTerminal() { return isatty(STDERR_FILENO) == 1; }

AnimateProgress::AnimateProgress(int total, bool bar)
    : total_(total), bar_(bar), start_(std::chrono::steady_clock::now()) {}

double AnimateProgress::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void AnimateProgress::frameDone(int frame, const std::string& file) {
  ++done_;
  const double s = seconds();
  const double fps = s > 0 ? done_ / s : 0;
  const double eta = fps > 0 ? (total_ - done_) / fps : 0;
  if (bar_) {
    constexpr int kWidth = 30;
    const int filled = total_ ? kWidth * done_ / total_ : kWidth;
    std::string bar(filled, '#');
    bar.resize(kWidth, '.');
    std::fprintf(stderr, "\r[%s] %d/%d frames  %.2f fps  ETA %.0f s ", bar.c_str(), done_, total_,
                 fps, eta);
  } else {
    std::fprintf(stderr, "frep animate: frame %d done (%d/%d), %.2f fps, ETA %.0f s: %s\n", frame,
                 done_, total_, fps, eta, file.c_str());
  }
  std::fflush(stderr);
}

void AnimateProgress::finish() {
  if (bar_ && done_ > 0) std::fputc('\n', stderr);
}

}  // namespace frep
