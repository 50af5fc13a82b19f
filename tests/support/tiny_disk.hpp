// A tmpfs of a few pages mounted over a fresh folder, for tests of a really full disk; mounting
// needs root, so elsewhere it is not mounted and says why (the test then skips).
#pragma once

#include <gtest/gtest.h>

#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

namespace phong::test {

struct TinyDisk {
  std::filesystem::path dir;
  bool mounted = false;
  std::string why_not;  // when not mounted

  // name: the folder's name in the test's temporary folder (the process id is appended, so
  // tests running at once do not share a disk); size: tmpfs's size option, e.g. "16k".
  TinyDisk(const std::string& name, const std::string& size) {
    dir = std::filesystem::path(::testing::TempDir()) / (name + "_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    if (geteuid() != 0) {
      why_not = "needs root to mount a tmpfs (running as uid " + std::to_string(geteuid()) + ")";
      return;
    }
    std::string options = "size=" + size;
    if (mount("tmpfs", dir.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, options.c_str()) != 0) {
      why_not = std::string("cannot mount a tmpfs: ") + std::strerror(errno);
      return;
    }
    mounted = true;
  }
  ~TinyDisk() {
    if (mounted) umount2(dir.c_str(), MNT_DETACH);
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  TinyDisk(const TinyDisk&) = delete;
  TinyDisk& operator=(const TinyDisk&) = delete;
};

}  // namespace phong::test
