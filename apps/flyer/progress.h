// Progress of long commands: a one-line bar on a terminal, plain log lines otherwise.
#pragma once

#include <chrono>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>

#include "core/format.h"

namespace flyer::cli {

/// Shows progress on stderr. On a terminal one line is redrawn at most five times a second;
/// elsewhere only the lines passed to log() appear (a line per item, for Slurm logs). `quiet`
/// (--quiet) silences both.
class Progress {
 public:
  explicit Progress(bool quiet = false);
  bool terminal() const { return terminal_; }
  /// Redraws the bar with `line` (terminal only, rate-limited unless `force`).
  void show(const std::string& line, bool force = false);
  /// A permanent line: on a terminal it replaces the bar, which is redrawn after it.
  void log(const std::string& line);
  /// Clears the bar (at the end).
  void finish();

 private:
  bool terminal_;
  bool quiet_;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_{};
  std::string bar_;
};

/// A frame counter for the render jobs' progress callback: "PREFIXframe 12/300  25.0 fps  ETA
/// 12s" on `progress`'s bar, from the first second on.
std::function<void(int, int)> frame_progress(Progress& progress, const std::string& prefix = "");

}  // namespace flyer::cli
