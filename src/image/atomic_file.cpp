#include "phong/image/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <string>
#include <system_error>
#include <vector>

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

namespace {

// The temporaries of the writes under way, for a signal handler to remove: fixed slots of
// fixed-size names, so the handler neither allocates nor locks. A slot is taken (its name
// written, then `used` set) by the writing thread and freed by it; the handler reads the slots
// whose `used` it sees set. A write whose temporary finds no free slot (more than kSlots at
// once), or whose name does not fit, is not removed on a signal: the next write to the same
// path removes it as stale.
struct LiveTemporaries {
  static constexpr std::size_t kSlots = 64, kLongest = 4096;
  struct Slot {
    std::atomic<bool> used{false};
    std::atomic<bool> taken{false};
    char path[kLongest];
  };
  std::array<Slot, kSlots> slots;

  int add(const std::filesystem::path& path) {
    const std::string& name = path.native();
    if (name.size() >= kLongest) return -1;
    for (std::size_t i = 0; i < kSlots; ++i) {
      bool expected = false;
      if (!slots[i].taken.compare_exchange_strong(expected, true)) continue;
      std::memcpy(slots[i].path, name.c_str(), name.size() + 1);
      slots[i].used.store(true, std::memory_order_release);
      return int(i);
    }
    return -1;
  }
  void remove(int slot) {
    if (slot < 0) return;
    slots[std::size_t(slot)].used.store(false, std::memory_order_release);
    slots[std::size_t(slot)].taken.store(false, std::memory_order_release);
  }
};

LiveTemporaries& live_temporaries() {
  static LiveTemporaries live;
  return live;
}

// A process that no longer runs: its pid names no process (a running one, or one of another
// user, which kill may not signal, is left alone).
bool has_ended(pid_t pid) { return ::kill(pid, 0) != 0 && errno == ESRCH; }

// Removes path.tmp-<pid>-<n> files of ended processes beside path.
void remove_stale_temporaries(const std::filesystem::path& path) {
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  const std::string prefix = path.filename().string() + ".tmp-";
  std::error_code ec;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());  // <pid>-<n>
    const std::size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos ||
        rest.find_first_not_of("0123456789-") != std::string::npos)
      continue;
    const long pid = std::strtol(rest.substr(0, dash).c_str(), nullptr, 10);
    if (pid > 0 && pid != long(getpid()) && has_ended(pid_t(pid)))
      std::filesystem::remove(it->path(), ec), ec.clear();
  }
}

extern "C" void remove_temporaries_and_end(int signal_number) {
  remove_live_temporaries();
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

}  // namespace

void remove_live_temporaries() noexcept {
  for (LiveTemporaries::Slot& slot : live_temporaries().slots)
    if (slot.used.load(std::memory_order_acquire)) ::unlink(slot.path);
}

void remove_temporaries_on_signals() {
  live_temporaries();  // made now, not first in a handler
  struct sigaction action {};
  action.sa_handler = remove_temporaries_and_end;
  sigemptyset(&action.sa_mask);
  for (int signal_number : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(signal_number, &action, nullptr);
}

const FileCalls& posix_file_calls() {
  static const FileCalls calls{
      [](const char* path) { return ::open(path, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666); },
      [](int fd, const void* data, std::size_t size) { return ::write(fd, data, size); },
      [](int fd) { return ::fsync(fd); },
      [](int fd) { return ::close(fd); },
      [](const char* from, const char* to) { return ::rename(from, to); },
      [](const char* path) { return ::unlink(path); },
      [](const char* existing, const char* new_path) { return ::link(existing, new_path); },
  };
  return calls;
}

std::filesystem::path temporary_path_for(const std::filesystem::path& path) {
  static std::atomic<int> counter{0};
  std::filesystem::path temp = path;
  temp += ".tmp-" + std::to_string(getpid()) + "-" + std::to_string(counter++);
  return temp;
}

Result<bool> write_to_descriptor(int fd, std::span<const std::uint8_t> bytes,
                                 const std::string& name) {
  if (int error = write_all(posix_file_calls(), fd, bytes))
    return Error{name + ": cannot write: " + reason(error)};
  return true;
}

AtomicFileSet::AtomicFileSet(const FileCalls& calls) : calls_(calls) {}

AtomicFileSet::~AtomicFileSet() { abandon(); }

void AtomicFileSet::abandon() noexcept {
  for (Staged& s : staged_) {
    if (!s.temporary.empty()) calls_.unlink(s.temporary.c_str());
    if (!s.backup.empty()) calls_.unlink(s.backup.c_str());
    live_temporaries().remove(s.slot);
    live_temporaries().remove(s.backup_slot);
  }
  staged_.clear();
}

Result<bool> AtomicFileSet::add(const std::filesystem::path& path,
                                std::span<const std::uint8_t> bytes) {
  remove_stale_temporaries(path);
  std::filesystem::path temp = temporary_path_for(path);
  // A file written over keeps its permissions (a 0600 image stays 0600); a new one gets the
  // umask's.
  struct stat old {};
  const bool replaces = ::stat(path.c_str(), &old) == 0 && S_ISREG(old.st_mode);
  // Known to the signal handlers before it exists: a signal between the two finds no file.
  const int slot = live_temporaries().add(temp);
  int fd = retry_on_interrupt([&] { return calls_.create(temp.c_str()); });
  if (fd < 0) {
    const int error = errno;
    live_temporaries().remove(slot);
    abandon();
    return failure(path, "cannot create a file beside it", error);
  }

  // Whatever fails next, the temporaries go and the targets stay as they were.
  auto fail = [&](const std::string& what, int error) {
    if (fd >= 0) calls_.close(fd);
    calls_.unlink(temp.c_str());
    live_temporaries().remove(slot);
    abandon();
    return failure(path, what, error);
  };
  if (replaces && ::fchmod(fd, old.st_mode & 07777) != 0)
    return fail("cannot keep its permissions", errno);
  if (int error = write_all(calls_, fd, bytes)) return fail("cannot write", error);
  // Flushed before the rename, so that after a crash the name never points at missing data.
  if (retry_on_interrupt([&] { return calls_.fsync(fd); }) != 0)
    return fail("cannot flush to disk", errno);
  int closed = calls_.close(fd);
  fd = -1;
  // close can report a deferred write error (NFS, quota): the file may be incomplete. Its EINTR
  // is not retried: Linux has closed the descriptor already.
  if (closed != 0 && errno != EINTR) return fail("cannot write", errno);
  staged_.push_back({path, std::move(temp), {}, slot, -1});
  return true;
}

Result<bool> AtomicFileSet::commit() {
  // One file needs no way back: a failed rename leaves its old file.
  const bool several = staged_.size() > 1;
  std::vector<bool> had_old(staged_.size(), false);
  for (std::size_t i = 0; several && i < staged_.size(); ++i) {
    Staged& s = staged_[i];
    struct stat info {};
    if (::lstat(s.target.c_str(), &info) != 0 || S_ISDIR(info.st_mode)) continue;
    had_old[i] = true;
    if (!calls_.link) continue;
    std::filesystem::path backup = temporary_path_for(s.target);
    const int slot = live_temporaries().add(backup);
    if (calls_.link(s.target.c_str(), backup.c_str()) == 0) {
      s.backup = std::move(backup);
      s.backup_slot = slot;
    } else {
      live_temporaries().remove(slot);
    }
  }
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    Staged& s = staged_[i];
    if (retry_on_interrupt([&] { return calls_.rename(s.temporary.c_str(), s.target.c_str()); }) !=
        0) {
      const int error = errno;
      for (std::size_t j = 0; j < i; ++j) {  // the ones renamed go back
        Staged& done = staged_[j];
        if (!done.backup.empty()) {
          if (calls_.rename(done.backup.c_str(), done.target.c_str()) == 0) done.backup.clear();
        } else if (!had_old[j]) {
          calls_.unlink(done.target.c_str());
        }
      }
      const std::filesystem::path target = s.target;
      abandon();
      return failure(target, "cannot replace the file", error);
    }
    s.temporary.clear();
  }
  for (Staged& s : staged_) {
    if (!s.backup.empty()) calls_.unlink(s.backup.c_str());
    s.backup.clear();
  }
  abandon();  // frees the slots; nothing is left to remove
  return true;
}

Result<bool> write_atomically(const std::filesystem::path& path,
                              std::span<const std::uint8_t> bytes, const FileCalls& calls) {
  AtomicFileSet set(calls);
  auto added = set.add(path, bytes);
  if (!added) return added;
  return set.commit();
}

}  // namespace phong
