#include "phong/image/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <string>
#include <system_error>

namespace phong {

namespace {

std::string reason(int error) { return std::generic_category().message(error); }

Result<bool> failure(const std::filesystem::path& path, const std::string& what, int error) {
  return Error{path.string() + ": " + what + ": " + reason(error)};
}

}  // namespace

std::optional<std::string> folder_refuses_files(const std::filesystem::path& path) {
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  struct stat info {};
  if (::stat(folder.c_str(), &info) != 0) return folder.string() + ": " + reason(errno);
  if (!S_ISDIR(info.st_mode)) return folder.string() + ": " + reason(ENOTDIR);
  // Creating a file needs write and search permission on its folder.
  if (::access(folder.c_str(), W_OK | X_OK) != 0) return folder.string() + ": " + reason(errno);
  return std::nullopt;
}

namespace {

template <class Call>
auto retry_on_interrupt(Call&& call) {
  for (;;) {
    auto r = call();
    if (r != -1 || errno != EINTR) return r;
  }
}

// Writes all of bytes, continuing after short writes. 0 or errno.
int write_all(const FileCalls& calls, int fd, std::span<const std::uint8_t> bytes) {
  while (!bytes.empty()) {
    // Some kernels cap one write at 2 GiB; keep each call well below that.
    std::size_t size = std::min<std::size_t>(bytes.size(), std::size_t(1) << 30);
    ssize_t n = retry_on_interrupt([&] { return calls.write(fd, bytes.data(), size); });
    if (n < 0) return errno;
    if (n == 0) return EIO;  // a write that makes no progress would loop for ever
    bytes = bytes.subspan(std::size_t(n));
  }
  return 0;
}

}  // namespace

const FileCalls& posix_file_calls() {
  static const FileCalls calls{
      [](const char* path) { return ::open(path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666); },
      [](int fd, const void* data, std::size_t size) { return ::write(fd, data, size); },
      [](int fd) { return ::fsync(fd); },
      [](int fd) { return ::close(fd); },
      [](const char* from, const char* to) { return ::rename(from, to); },
      [](const char* path) { return ::unlink(path); },
  };
  return calls;
}

std::filesystem::path temporary_path_for(const std::filesystem::path& path) {
  static std::atomic<int> counter{0};
  std::filesystem::path temp = path;
  temp += ".tmp-" + std::to_string(getpid()) + "-" + std::to_string(counter++);
  return temp;
}

Result<bool> write_atomically(const std::filesystem::path& path,
                              std::span<const std::uint8_t> bytes, const FileCalls& calls) {
  std::filesystem::path temp = temporary_path_for(path);
  // A file written over keeps its permissions (a 0600 image stays 0600); a new one gets the
  // umask's.
  struct stat old {};
  const bool replaces = ::stat(path.c_str(), &old) == 0 && S_ISREG(old.st_mode);
  int fd = retry_on_interrupt([&] { return calls.create(temp.c_str()); });
  if (fd < 0) return failure(path, "cannot create a file beside it", errno);

  // Whatever fails next, the temporary goes and the target stays as it was.
  auto abandon = [&](const std::string& what, int error) {
    if (fd >= 0) calls.close(fd);
    calls.unlink(temp.c_str());
    return failure(path, what, error);
  };
  if (replaces && ::fchmod(fd, old.st_mode & 07777) != 0)
    return abandon("cannot keep its permissions", errno);
  if (int error = write_all(calls, fd, bytes)) return abandon("cannot write", error);
  // Flushed before the rename, so that after a crash the name never points at missing data.
  if (retry_on_interrupt([&] { return calls.fsync(fd); }) != 0)
    return abandon("cannot flush to disk", errno);
  int closed = calls.close(fd);
  fd = -1;
  // close can report a deferred write error (NFS, quota): the file may be incomplete. Its EINTR
  // is not retried: Linux has closed the descriptor already.
  if (closed != 0 && errno != EINTR) return abandon("cannot write", errno);
  if (retry_on_interrupt([&] { return calls.rename(temp.c_str(), path.c_str()); }) != 0)
    return abandon("cannot replace the file", errno);
  return true;
}

}  // namespace phong
