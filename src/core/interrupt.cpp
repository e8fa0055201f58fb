#include "core/interrupt.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstddef>
#include <cstring>

namespace flyer {
namespace {

// What the handler may touch: fixed storage and atomics only (no allocation, no locks).
constexpr int kSlots = 256;
enum SlotState : int { kFree = 0, kWriting = 1, kActive = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  bool folder = false;
  char path[PATH_MAX] = {};
};

Slot g_slots[kSlots];

// The children to pass a signal on to: 0 is a free slot.
constexpr int kChildren = 16;
std::atomic<pid_t> g_children[kChildren];

// Removes the files of a flat folder, then the folder, with system calls alone
// (async-signal-safe: getdents64 instead of opendir's allocation).
void empty_flat_folder(const char* path) {
  const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    alignas(8) char buf[8192];
    for (;;) {
      const long n = ::syscall(SYS_getdents64, fd, buf, sizeof buf);
      if (n <= 0) break;
      for (long at = 0; at < n;) {
        // struct linux_dirent64: d_ino (8), d_off (8), d_reclen (2), d_type (1), d_name.
        unsigned short reclen = 0;
        std::memcpy(&reclen, buf + at + 16, sizeof reclen);
        const char* name = buf + at + 19;
        if (std::strcmp(name, ".") != 0 && std::strcmp(name, "..") != 0) ::unlinkat(fd, name, 0);
        at += reclen;
      }
    }
    ::close(fd);
  }
}

void remove_flat_folder(const char* path) {
  // The writer threads still run: one may have renamed a last frame in after the folder was
  // emptied, so empty it again until it goes.
  for (int attempt = 0; attempt < 100; ++attempt) {
    empty_flat_folder(path);
    if (::rmdir(path) == 0 || errno != ENOTEMPTY) return;
  }
}

void on_interrupt(int sig) {
  // The helpers first: they end (and clean up after themselves) before their outputs go.
  for (std::atomic<pid_t>& c : g_children) {
    const pid_t pid = c.load(std::memory_order_acquire);
    if (pid <= 0) continue;
    ::kill(pid, sig);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  for (Slot& s : g_slots) {
    if (s.state.load(std::memory_order_acquire) != kActive) continue;
    if (s.folder) {
      remove_flat_folder(s.path);
    } else {
      ::unlink(s.path);
    }
  }
  ::_exit(128 + sig);
}

}  // namespace

void remove_temporaries_on_interrupt() {
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  sigaddset(&sa.sa_mask, SIGINT);
  sigaddset(&sa.sa_mask, SIGTERM);
  for (const int sig : {SIGINT, SIGTERM}) {
    // A signal ignored on entry stays ignored (nohup, a background job of a script).
    struct sigaction before {};
    if (::sigaction(sig, nullptr, &before) == 0 && before.sa_handler == SIG_IGN) continue;
    ::sigaction(sig, &sa, nullptr);
  }
}

InterruptGuard::InterruptGuard(const std::filesystem::path& path, bool folder) {
  const std::filesystem::path absolute = std::filesystem::absolute(path);
  const std::string& text = absolute.native();
  if (text.size() >= PATH_MAX) return;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kWriting)) continue;
    std::memcpy(g_slots[i].path, text.c_str(), text.size() + 1);
    g_slots[i].folder = folder;
    g_slots[i].state.store(kActive, std::memory_order_release);
    slot_ = i;
    return;
  }
}

InterruptGuard::~InterruptGuard() {
  release();
}

InterruptGuard::InterruptGuard(InterruptGuard&& other) noexcept : slot_(other.slot_) {
  other.slot_ = -1;
}

InterruptGuard& InterruptGuard::operator=(InterruptGuard&& other) noexcept {
  if (this != &other) {
    release();
    slot_ = other.slot_;
    other.slot_ = -1;
  }
  return *this;
}

InterruptChild::InterruptChild(pid_t pid) {
  for (int i = 0; i < kChildren && pid > 0; ++i) {
    pid_t expected = 0;
    if (g_children[i].compare_exchange_strong(expected, pid)) {
      slot_ = i;
      return;
    }
  }
}

InterruptChild::~InterruptChild() {
  if (slot_ >= 0) g_children[slot_].store(0, std::memory_order_release);
}

void InterruptGuard::release() {
  if (slot_ >= 0) g_slots[slot_].state.store(kFree, std::memory_order_release);
  slot_ = -1;
}

}  // namespace flyer
