// Fault injection for outputs (docs/reliability.md): every file-system call of a write fails in
// turn through the FileCalls seam, a real full disk (a tiny tmpfs, as root), and a process killed
// in the middle of its write. The promise each time: the path holds the old file, intact, or the
// complete new one; after a clean failure no temporary is left; the error names path and reason.
#include "image_writer.hpp"
#include "support/tiny_disk.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

namespace phong {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A fresh folder holding out.png (or out.exr) with known old content.
struct Folder {
  fs::path dir, target;
  std::string old_bytes = "the previous image, which must survive";
  explicit Folder(const std::string& name, const std::string& file = "out.png") {
    dir = fs::path(::testing::TempDir()) / ("fault_" + name + "_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    target = dir / file;
    std::ofstream(target, std::ios::binary) << old_bytes;
  }
  ~Folder() { fs::remove_all(dir); }
  void expect_untouched() const {
    EXPECT_EQ(read_all(target), old_bytes);
    EXPECT_EQ(names_in(dir), std::vector<std::string>{target.filename().string()})
        << "a temporary was left";
  }
};

Image noise(int w, int h) {
  std::mt19937 rng(9);
  Image image(w, h);
  for (Color& c : image.pixels)
    c = {float(rng() % 256) / 255, float(rng() % 256) / 255, float(rng() % 256) / 255};
  return image;
}

enum class Step { create, write, fsync, close, rename };

// POSIX calls, except that one step fails with the given errno.
FileCalls failing_at(Step step, int error) {
  FileCalls calls = posix_file_calls();
  auto fail = [error] {
    errno = error;
    return -1;
  };
  switch (step) {
    case Step::create: calls.create = [fail](const char*) { return fail(); }; break;
    case Step::write:
      calls.write = [fail](int, const void*, std::size_t) { return ssize_t(fail()); };
      break;
    case Step::fsync: calls.fsync = [fail](int) { return fail(); }; break;
    case Step::close:
      calls.close = [fail](int fd) {
        ::close(fd);  // really closed, as Linux does even when close reports an error
        return fail();
      };
      break;
    case Step::rename: calls.rename = [fail](const char*, const char*) { return fail(); }; break;
  }
  return calls;
}

struct Fault {
  Step step;
  int error;
  const char* what;
};

TEST(OutputFaults, EachFailingCallLeavesTheOldFileAndNoTemporary) {
  const Fault faults[] = {{Step::create, EACCES, "cannot create a file beside it"},
                          {Step::write, ENOSPC, "cannot write"},
                          {Step::write, EIO, "cannot write"},
                          {Step::fsync, EIO, "cannot flush to disk"},
                          {Step::close, EDQUOT, "cannot write"},
                          {Step::rename, EXDEV, "cannot replace the file"}};
  for (const char* file : {"out.png", "out.exr"}) {
    for (const Fault& f : faults) {
      Folder folder("calls", file);
      auto r = write_image_with(folder.target, noise(64, 64), {}, failing_at(f.step, f.error));
      ASSERT_FALSE(r) << f.what;
      std::string expected = folder.target.string() + ": " + f.what + ": " + std::strerror(f.error);
      EXPECT_EQ(r.error().message, expected);
      folder.expect_untouched();
    }
  }
}

TEST(OutputFaults, AFileWrittenOverKeepsItsPermissions) {
  for (fs::perms mode : {fs::perms::owner_read | fs::perms::owner_write,
                         fs::perms::owner_all | fs::perms::group_read}) {
    Folder folder("mode");
    fs::permissions(folder.target, mode);
    ASSERT_TRUE(write_image_with(folder.target, noise(8, 8), {}, posix_file_calls()));
    EXPECT_EQ(fs::status(folder.target).permissions(), mode);
    EXPECT_NE(read_all(folder.target), folder.old_bytes);
  }
}

TEST(OutputFaults, ShortAndInterruptedWritesStillWriteTheWholeFile) {
  Folder folder("short");
  FileCalls calls = posix_file_calls();
  int call = 0;
  calls.write = [&call](int fd, const void* data, std::size_t size) -> ssize_t {
    if (call++ % 2 == 0) {
      errno = EINTR;
      return -1;
    }
    return ::write(fd, data, std::min<std::size_t>(size, 777));
  };
  Image image = noise(50, 40);
  ASSERT_TRUE(write_image_with(folder.target, image, {}, calls));
  EXPECT_GT(call, 10);
  auto back = read_png(folder.target);
  ASSERT_TRUE(back) << back.error().message;
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    EXPECT_EQ(to_unorm8(back.value().pixels[i].g), to_unorm8(image.pixels[i].g));
  EXPECT_EQ(names_in(folder.dir).size(), 1u);
}

TEST(OutputFaults, AProcessKilledInTheMiddleOfItsWriteLeavesTheOldFile) {
  Folder folder("killed");
  pid_t child = fork();
  ASSERT_NE(child, -1);
  if (child == 0) {
    // Writes part of the file for real, then dies as a SIGKILL would take it: no cleanup runs.
    FileCalls calls = posix_file_calls();
    calls.write = [](int fd, const void* data, std::size_t size) -> ssize_t {
      if (::write(fd, data, size / 2) < 0) _exit(3);
      raise(SIGKILL);
      return -1;
    };
    (void)write_image_with(folder.target, noise(256, 256), {}, calls);
    _exit(4);  // not reached
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "status " << status;
  EXPECT_EQ(read_all(folder.target), folder.old_bytes);
  // What the killed process leaves is its temporary, partly written, beside the target.
  auto names = names_in(folder.dir);
  ASSERT_EQ(names.size(), 2u);
  fs::path temporary = folder.dir / (names[0] == "out.png" ? names[1] : names[0]);
  EXPECT_EQ(temporary.filename().string().rfind("out.png.tmp-" + std::to_string(child) + "-", 0),
            0u);
  EXPECT_GT(fs::file_size(temporary), 0u);
}

TEST(OutputFaults, SigintAndSigtermDuringAWriteRemoveItsTemporary) {
  for (int signal_number : {SIGINT, SIGTERM}) {
    Folder folder("signalled");
    pid_t child = fork();
    ASSERT_NE(child, -1);
    if (child == 0) {
      remove_temporaries_on_signals();
      // Writes part of the file, then waits (as a large EXR on a slow disk does) to be signalled.
      FileCalls calls = posix_file_calls();
      calls.write = [](int fd, const void* data, std::size_t size) -> ssize_t {
        if (::write(fd, data, size / 2) < 0) _exit(3);
        for (;;) pause();
      };
      (void)write_image_with(folder.target, noise(256, 256), {}, calls);
      _exit(4);  // not reached
    }
    // The temporary appears, partly written; then the signal.
    bool written = false;
    for (int tries = 0; tries < 2000 && !written; ++tries) {
      for (const std::string& name : names_in(folder.dir))
        if (name != "out.png" && fs::file_size(folder.dir / name) > 0) written = true;
      if (!written) usleep(1000);
    }
    ASSERT_TRUE(written) << "the child's temporary did not appear";
    ASSERT_EQ(kill(child, signal_number), 0);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number) << "status " << status;
    folder.expect_untouched();
  }
}

TEST(OutputFaults, AWriteRemovesTheTemporariesOfEndedProcessesOnly) {
  Folder folder("stale");
  // An ended process's pid: a child that has exited and been waited for.
  pid_t ended = fork();
  ASSERT_NE(ended, -1);
  if (ended == 0) _exit(0);
  ASSERT_EQ(waitpid(ended, nullptr, 0), ended);
  const fs::path stale = folder.dir / ("out.png.tmp-" + std::to_string(ended) + "-0");
  const fs::path running = folder.dir / ("out.png.tmp-" + std::to_string(getppid()) + "-0");
  const fs::path other = folder.dir / ("other.png.tmp-" + std::to_string(ended) + "-0");
  for (const fs::path& p : {stale, running, other}) std::ofstream(p) << "left behind";
  ASSERT_TRUE(write_image_with(folder.target, noise(8, 8), {}, posix_file_calls()));
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(running));  // its process may still be writing it
  EXPECT_TRUE(fs::exists(other));    // another file's
}

TEST(OutputFaults, ARealFullDiskFailsCleanly) {
  test::TinyDisk disk("tiny_disk", "16k");
  if (!disk.mounted) GTEST_SKIP() << "full-disk test skipped: " << disk.why_not;
  for (const char* file : {"out.png", "out.exr"}) {
    fs::path target = disk.dir / file;
    std::string old_bytes = "old";
    std::ofstream(target, std::ios::binary) << old_bytes;
    auto r = write_image(target, noise(200, 200));  // about 120 KB of noise: cannot fit
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().message, target.string() + ": cannot write: " + std::strerror(ENOSPC));
    EXPECT_EQ(read_all(target), old_bytes);
    EXPECT_EQ(names_in(disk.dir), std::vector<std::string>{file});
    fs::remove(target);
  }
}

// Three targets with old content, for a set written over them.
struct OldSet {
  fs::path dir;
  std::vector<fs::path> targets;
  explicit OldSet(const std::string& name) {
    dir = fs::path(::testing::TempDir()) / ("fault_set_" + name + "_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const char* file : {"a.png", "a.diffuse.png", "a.normal.png"}) {
      targets.push_back(dir / file);
      std::ofstream(targets.back(), std::ios::binary) << "old " << file;
    }
  }
  ~OldSet() { fs::remove_all(dir); }
  void expect_untouched() const {
    for (const fs::path& t : targets) EXPECT_EQ(read_all(t), "old " + t.filename().string()) << t;
    EXPECT_EQ(names_in(dir).size(), targets.size()) << "a temporary was left";
  }
};

std::vector<std::uint8_t> bytes_of(const std::string& text) { return {text.begin(), text.end()}; }

TEST(OutputSets, AppearAllTogether) {
  OldSet set("together");
  AtomicFileSet files;
  for (const fs::path& t : set.targets) ASSERT_TRUE(files.add(t, bytes_of("new")));
  for (const fs::path& t : set.targets) EXPECT_EQ(read_all(t), "old " + t.filename().string());
  ASSERT_TRUE(files.commit());
  for (const fs::path& t : set.targets) EXPECT_EQ(read_all(t), "new");
  EXPECT_EQ(names_in(set.dir).size(), 3u);
}

TEST(OutputSets, AFailedWriteOfOneFileLeavesEveryOldFileAndNoTemporary) {
  OldSet set("failed_write");
  int writes = 0;
  FileCalls calls = posix_file_calls();
  calls.write = [&](int fd, const void* data, std::size_t size) -> ssize_t {
    if (++writes == 2) {  // the second file's
      errno = ENOSPC;
      return -1;
    }
    return ::write(fd, data, size);
  };
  AtomicFileSet files(calls);
  ASSERT_TRUE(files.add(set.targets[0], bytes_of("new")));
  auto r = files.add(set.targets[1], bytes_of("new"));
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message,
            set.targets[1].string() + ": cannot write: " + std::strerror(ENOSPC));
  set.expect_untouched();
}

TEST(OutputSets, AFailedRenamePutsBackTheFilesAlreadyRenamed) {
  OldSet set("failed_rename");
  const fs::path fresh = set.dir / "a.depth.png";  // no old file: it must not appear
  int renames = 0;
  FileCalls calls = posix_file_calls();
  calls.rename = [&](const char* from, const char* to) {
    // The third of the set's renames fails; the put-back renames after it succeed.
    if (++renames == 3) {
      errno = EIO;
      return -1;
    }
    return ::rename(from, to);
  };
  AtomicFileSet files(calls);
  ASSERT_TRUE(files.add(fresh, bytes_of("new")));
  for (const fs::path& t : set.targets) ASSERT_TRUE(files.add(t, bytes_of("new")));
  auto r = files.commit();
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message,
            set.targets[1].string() + ": cannot replace the file: " + std::strerror(EIO));
  EXPECT_FALSE(fs::exists(fresh));
  set.expect_untouched();
}

TEST(OutputSets, ASetNotCommittedLeavesNoTemporary) {
  OldSet set("abandoned");
  {
    AtomicFileSet files;
    for (const fs::path& t : set.targets) ASSERT_TRUE(files.add(t, bytes_of("new")));
  }
  set.expect_untouched();
}

TEST(OutputSets, ARealFullDiskLeavesTheWholeOldSet) {
  test::TinyDisk disk("tiny_disk_set", "64k");
  if (!disk.mounted) GTEST_SKIP() << "full-disk test skipped: " << disk.why_not;
  std::vector<fs::path> targets;
  for (const char* file : {"a.png", "a.diffuse.png", "a.normal.png"}) {
    targets.push_back(disk.dir / file);
    std::ofstream(targets.back(), std::ios::binary) << "old";
  }
  // About 30 KB of noise each: the first fits on the disk, the three do not.
  const Image image = noise(100, 100);
  auto bytes = encode_image(targets[0], image, {});
  ASSERT_TRUE(bytes);
  ASSERT_GT(bytes.value().size(), 20000u);
  AtomicFileSet files;
  Result<bool> r = true;
  for (const fs::path& t : targets)
    if (r = files.add(t, bytes.value()); !r) break;
  ASSERT_FALSE(r) << "the disk took all three";
  EXPECT_NE(r.error().message.find(std::strerror(ENOSPC)), std::string::npos) << r.error().message;
  for (const fs::path& t : targets) EXPECT_EQ(read_all(t), "old") << t;
  EXPECT_EQ(names_in(disk.dir).size(), 3u);
}

}  // namespace
}  // namespace phong
