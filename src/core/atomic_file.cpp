#include "core/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <sstream>
#include <vector>

#include "core/error.h"

namespace flyer {
namespace {

std::filesystem::path temp_sibling(const std::filesystem::path& path) {
  // pid plus a counter keeps concurrent writers (threads or processes) apart.
  static std::atomic<unsigned> counter{0};
  std::string name = "." + path.filename().string() + ".tmp." + std::to_string(::getpid()) + "." +
                     std::to_string(counter++);
  return path.parent_path() / name;
}

// fsync of a file or folder by path; errno on failure, 0 on success. Folders on file systems
// that cannot sync them (EINVAL) count as synced.
int sync_path(const std::filesystem::path& path, bool folder) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | (folder ? O_DIRECTORY : 0));
  if (fd < 0) return errno;
  int err = ::fsync(fd) == 0 ? 0 : errno;
  ::close(fd);
  if (folder && (err == EINVAL || err == ENOTSUP)) err = 0;
  return err;
}

struct DeclaredInput {
  dev_t device;
  ino_t inode;
  std::string path;
};

std::mutex& inputs_mutex() {
  static std::mutex m;
  return m;
}

std::vector<DeclaredInput>& declared_inputs() {
  static std::vector<DeclaredInput> inputs;
  return inputs;
}

}  // namespace

void declare_input(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return;
  const std::lock_guard<std::mutex> lock(inputs_mutex());
  declared_inputs().push_back({st.st_dev, st.st_ino, path.string()});
}

void refuse_input_as_output(const std::filesystem::path& path, const std::string& what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;  // nothing there yet: nothing to lose
  const std::lock_guard<std::mutex> lock(inputs_mutex());
  for (const DeclaredInput& in : declared_inputs()) {
    if (in.device == st.st_dev && in.inode == st.st_ino) {
      throw InputError((what.empty() ? "" : what + " ") + path.string() + ": is the input " +
                       in.path + "; an output may not replace an input");
    }
  }
}

int remove_stale_temporaries(const std::filesystem::path& dir) {
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    // .NAME.tmp.PID or .NAME.tmp.PID.N, as temp_sibling and the PNG-frame folders name them.
    const std::string name = entry.path().filename().string();
    const std::size_t at = name.rfind(".tmp.");
    if (name.empty() || name[0] != '.' || at == std::string::npos || at == 0) continue;
    const std::string rest = name.substr(at + 5);
    const std::size_t digits = rest.find_first_not_of("0123456789");
    if (digits == 0 || (digits != std::string::npos && rest[digits] != '.')) continue;
    const long pid = std::strtol(rest.c_str(), nullptr, 10);
    if (pid <= 0) continue;
    // Its writer still runs (or belongs to someone else: EPERM): leave it.
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    std::error_code rm;
    std::filesystem::remove_all(entry.path(), rm);
    if (!rm) ++removed;
  }
  return removed;
}

void sync_directory(const std::filesystem::path& dir) {
  const std::filesystem::path d = dir.empty() ? std::filesystem::path(".") : dir;
  if (const int err = sync_path(d, true); err != 0) {
    throw InputError(d.string() + ": cannot sync the folder: " + std::strerror(err));
  }
}

PendingFile::PendingFile(std::filesystem::path path)
    : path_(std::move(path)), temp_(temp_sibling(path_)) {
  refuse_input_as_output(path_);
  guard_ = InterruptGuard(temp_, false);
}

PendingFile::~PendingFile() {
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void PendingFile::commit() {
  // The data reaches the disk before the name does, and the name before commit() returns:
  // after a power cut the path holds the old file or the whole new one.
  if (const int err = sync_path(temp_, false); err != 0) {
    throw InputError(path_.string() + ": cannot write: " + std::strerror(err));
  }
  std::error_code ec;
  std::filesystem::rename(temp_, path_, ec);
  if (ec) {
    throw InputError(path_.string() +
                     ": cannot move the finished file into place: " + ec.message());
  }
  committed_ = true;
  guard_.release();
  sync_directory(path_.parent_path());
}

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  PendingFile pending(path);
  {
    std::FILE* f = std::fopen(pending.temp_path().c_str(), "wb");
    if (f == nullptr) {
      throw InputError(path.string() + ": cannot write: " + std::strerror(errno));
    }
    const bool ok = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size() &&
                    std::fflush(f) == 0;
    const int saved = errno;
    const bool closed = std::fclose(f) == 0;
    if (!ok || !closed) {
      throw InputError(path.string() + ": cannot write: " + std::strerror(saved));
    }
  }
  pending.commit();
}

bool write_file_if_changed(const std::filesystem::path& path, std::string_view contents) {
  refuse_input_as_output(path);
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec) &&
      std::filesystem::file_size(path, ec) == contents.size() && !ec) {
    try {
      if (read_file(path) == contents) return false;
    } catch (const InputError&) {
      // unreadable: write it again
    }
  }
  write_file_atomically(path, contents);
  return true;
}

std::string read_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path.string() + ": is a directory, expected a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path.string() + ": cannot open: " + std::strerror(errno));
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path.string() + ": read error");
  return ss.str();
}

}  // namespace flyer
