#include "progress.h"

#include <unistd.h>

#include <algorithm>

namespace flyer::cli {

Progress::Progress(bool quiet) : terminal_(::isatty(STDERR_FILENO) == 1), quiet_(quiet) {}

void Progress::show(const std::string& line, bool force) {
  if (!terminal_ || quiet_) return;
  std::lock_guard lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  bar_ = line;
  std::fprintf(stderr, "\r\033[K%s", line.c_str());
  std::fflush(stderr);
}

void Progress::log(const std::string& line) {
  if (quiet_) return;
  std::lock_guard lock(mutex_);
  if (terminal_) {
    std::fprintf(stderr, "\r\033[K%s\n%s", line.c_str(), bar_.c_str());
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

void Progress::finish() {
  std::lock_guard lock(mutex_);
  if (terminal_ && !bar_.empty()) std::fprintf(stderr, "\r\033[K");
  bar_.clear();
  std::fflush(stderr);
}

std::function<void(int, int)> frame_progress(Progress& progress, const std::string& prefix) {
  const auto t0 = std::chrono::steady_clock::now();
  return [&progress, prefix, t0](int done, int n) {
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (el < 1.0 && done < n) return;
    char line[160];
    std::snprintf(line, sizeof line, "%sframe %d/%d  %.1f fps  ETA %s", prefix.c_str(), done, n,
                  done / el, format_duration((n - done) / std::max(done / el, 1e-9)).c_str());
    progress.show(line, done == n);
  };
}

}  // namespace flyer::cli
