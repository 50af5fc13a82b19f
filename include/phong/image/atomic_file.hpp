// Writing a file so that readers see either the old file or the complete new one: the bytes go
// to a temporary file beside the target, are flushed to disk (fsync), and the temporary is
// renamed over the target. The file-system calls are a seam so tests can make any one fail.
#pragma once

#include "phong/result.hpp"

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace phong {

// The calls an atomic write makes, with POSIX meanings: -1 and errno on failure.
struct FileCalls {
  std::function<int(const char* path)>
      create;  // open(path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666)
  std::function<ssize_t(int fd, const void* data, std::size_t size)> write;
  std::function<int(int fd)> fsync;
  std::function<int(int fd)> close;
  std::function<int(const char* from, const char* to)> rename;
  std::function<int(const char* path)> unlink;
  std::function<int(const char* existing, const char* new_path)> link = {};
};

const FileCalls& posix_file_calls();

// The temporary's name: path + ".tmp-<pid>-<n>", in the target's folder so the rename cannot
// cross file systems, and recognisable should a killed process leave one behind.
std::filesystem::path temporary_path_for(const std::filesystem::path& path);

// Why an atomic write to path could not create its temporary, checked before any work that would
// produce the bytes: the folder path names ("." for a bare name) does not exist, is not a
// folder, or this process may not create files in it. One line naming the folder and the
// system's reason; nothing when the folder takes new files.
std::optional<std::string> folder_refuses_files(const std::filesystem::path& path);

// Writes bytes to path atomically. On failure the target is untouched, the temporary is removed,
// and the error is one line naming path and the system's reason ("...: No space left on device").
// Temporaries a killed process left beside path (path.tmp-<pid>-<n> of a process that no longer
// runs) are removed first.
Result<bool> write_atomically(const std::filesystem::path& path,
                              std::span<const std::uint8_t> bytes,
                              const FileCalls& calls = posix_file_calls());

// Files that appear together or not at all (an image and its AOVs). add() writes each file's
// bytes to a temporary beside it and flushes it; commit() renames them all over their targets.
// When an add() or the commit() fails, every temporary is removed and every target is as it was:
// commit() keeps a hard link to each file it replaces until all are renamed, and renames those
// back over the targets (removing the new files that had no old one) if a rename fails. Where
// the file system has no hard links, a target whose link fails is replaced without one, so a
// later rename failure leaves it new. A set destroyed uncommitted removes its temporaries.
// Errors are write_atomically's, naming the file.
class AtomicFileSet {
 public:
  explicit AtomicFileSet(const FileCalls& calls = posix_file_calls());
  ~AtomicFileSet();
  AtomicFileSet(const AtomicFileSet&) = delete;
  AtomicFileSet& operator=(const AtomicFileSet&) = delete;

  Result<bool> add(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);
  Result<bool> commit();

 private:
  struct Staged {
    std::filesystem::path target, temporary, backup;  // backup: empty until commit links one
    int slot = -1;         // the temporary's slot for the signal handlers
    int backup_slot = -1;  // the backup's
  };
  void abandon() noexcept;

  const FileCalls& calls_;
  std::vector<Staged> staged_;
};

// Writes all of bytes to an open descriptor (standard output for `-o -`), continuing after
// short writes and EINTR; the error names `name` and the system's reason.
Result<bool> write_to_descriptor(int fd, std::span<const std::uint8_t> bytes,
                                 const std::string& name);

// Removes the temporaries of the writes under way in this process. Async-signal-safe: for a
// SIGINT or SIGTERM handler, which then ends the process (remove_temporaries_on_signals).
void remove_live_temporaries() noexcept;
// Installs handlers for SIGINT, SIGTERM and SIGHUP that remove the live temporaries and then end
// the process as the signal would have (the command line calls it once, first thing).
void remove_temporaries_on_signals();

}  // namespace phong
