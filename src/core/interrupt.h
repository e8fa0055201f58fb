// Ctrl-C and kill leave nothing half-written: the temporary files and folders of the writers
// that are open when SIGINT or SIGTERM arrives are removed before the process exits.
#pragma once

#include <sys/types.h>

#include <filesystem>

namespace flyer {

/// Installs the SIGINT and SIGTERM handlers: each removes every registered temporary, then
/// ends the process with status 128 + the signal (130, 143), as shells report it. A signal
/// the process was started ignoring (nohup; a script's background job) stays ignored.
void remove_temporaries_on_interrupt();

/// A temporary file (or a flat folder of files) removed if the process is interrupted while it
/// lives; the owner removes or renames it as before. Registration is a fixed table: past its
/// size a temporary is simply not covered (the next job in the folder removes it as stale).
class InterruptGuard {
 public:
  InterruptGuard() = default;
  InterruptGuard(const std::filesystem::path& path, bool folder);
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  InterruptGuard(InterruptGuard&& other) noexcept;
  InterruptGuard& operator=(InterruptGuard&& other) noexcept;

  /// Stops covering the path (it was renamed into place or removed).
  void release();

 private:
  int slot_ = -1;
};

/// A child process (a helper program this process runs and waits for) that SIGINT or SIGTERM
/// is passed on to: the handler sends it the signal and waits for it to end before removing
/// the temporaries and exiting, so no helper outlives the command and writes on.
class InterruptChild {
 public:
  explicit InterruptChild(pid_t pid);
  ~InterruptChild();
  InterruptChild(const InterruptChild&) = delete;
  InterruptChild& operator=(const InterruptChild&) = delete;

 private:
  int slot_ = -1;
};

}  // namespace flyer
