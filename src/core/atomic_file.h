// Writing files so that a reader never sees a half-written one and nothing a user has is lost.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "core/interrupt.h"

namespace flyer {

/// Writes `contents` to `path` through a temporary file in the same directory, then renames it
/// into place. On failure the temporary file is removed, any existing `path` is left as it was,
/// and an InputError names the path.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

/// The same, but only when `path` does not already hold exactly `contents`: a job re-run over
/// its own outputs leaves what did not change untouched, dates and all. Returns whether it wrote.
bool write_file_if_changed(const std::filesystem::path& path, std::string_view contents);

/// fsyncs a folder, so that a rename into it survives a power cut; InputError on failure.
void sync_directory(const std::filesystem::path& dir);

/// Removes the temporary files and folders that writers killed with SIGKILL left in `dir`
/// (".NAME.tmp.PID..." of a process that is gone); those of running processes stay. Returns
/// how many it removed. Jobs that restart in a folder (batch renders, resumed runs) call it.
int remove_stale_temporaries(const std::filesystem::path& dir);

/// Declares `path` an input of this process (a genome, a recording the user named): from now on
/// no output may be written onto it. Only existing regular files count; the file itself is
/// kept (device and inode), so a path through `..`, a symlink or a hard link is the same input.
void declare_input(const std::filesystem::path& path);

/// Throws InputError "OUT: is the input IN; an output may not replace an input" when `path` is
/// a declared input (`what`, e.g. "--out", is put in front when given). Every writer below
/// calls it before it writes.
void refuse_input_as_output(const std::filesystem::path& path, const std::string& what = "");

/// Reads a whole file; throws InputError naming the path when it cannot be read.
std::string read_file(const std::filesystem::path& path);

/// A temporary sibling of `path` for a writer that streams its output (MP4 encoders, large
/// recordings): call commit() to rename it onto `path`; destruction without commit removes it,
/// and so does SIGINT or SIGTERM (remove_temporaries_on_interrupt).
class PendingFile {
 public:
  explicit PendingFile(std::filesystem::path path);
  ~PendingFile();
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

  /// The temporary path to write to.
  const std::filesystem::path& temp_path() const { return temp_; }
  /// The final path.
  const std::filesystem::path& path() const { return path_; }
  /// fsyncs the temporary file, renames it onto the final path and fsyncs the folder; throws
  /// InputError on failure.
  void commit();

 private:
  std::filesystem::path path_;
  std::filesystem::path temp_;
  InterruptGuard guard_;  ///< Ctrl-C removes the temporary too.
  bool committed_ = false;
};

}  // namespace flyer
