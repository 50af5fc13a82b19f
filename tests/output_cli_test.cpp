// phong render's outputs when the disk fails it or it is killed (docs/reliability.md): a real
// full disk (a tiny tmpfs, as root) and SIGKILL at many moments of a run.
#include <gtest/gtest.h>

#include "cli_support.hpp"
#include "phong/image/image.hpp"
#include "support/tiny_disk.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

extern char** environ;

namespace phong::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(CliOutputs, AFullDiskExitsOneWithOneMessageNamingThePathAndTheReason) {
  TinyDisk disk("cli_tiny_disk", "16k");
  if (!disk.mounted) GTEST_SKIP() << "full-disk test skipped: " << disk.why_not;
  for (const char* file : {"out.png", "out.exr"}) {
    fs::path out = disk.dir / file;
    std::ofstream(out) << "old";
    RunResult r = run_phong("render -q -o " + out.string() + " --size 320x180 --samples 1");
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.err, "phong: " + out.string() + ": cannot write: No space left on device\n");
    EXPECT_EQ(read_all(out.string()), "old");
    EXPECT_EQ(names_in(disk.dir), std::vector<std::string>{file});
    fs::remove(out);
  }
}

TEST(CliOutputs, AFullDiskLeavesTheOldImageAndItsAovsTogether) {
  // 48 KiB: the 200x150 image (about 23 KB) fits beside the three old files, its diffuse AOV
  // (about 21 KB) does not fit as well.
  TinyDisk disk("cli_tiny_disk_set", "48k");
  if (!disk.mounted) GTEST_SKIP() << "full-disk test skipped: " << disk.why_not;
  const std::vector<std::string> set{"a.diffuse.png", "a.normal.png", "a.png"};
  for (const std::string& file : set) std::ofstream(disk.dir / file) << "old " << file;
  const std::string render =
      "render -q --size 200x150 --samples 1 -o " + (disk.dir / "a.png").string();
  RunResult r = run_phong(render + " --aov diffuse,normal");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  for (const std::string& file : set)
    EXPECT_EQ(read_all((disk.dir / file).string()), "old " + file) << file;
  EXPECT_EQ(names_in(disk.dir), set) << "a temporary was left";
  // The image alone fits: the set failed on its AOV, and still nothing of it appeared.
  RunResult alone = run_phong(render);
  EXPECT_EQ(alone.exit_code, 0) << alone.err;
  EXPECT_NE(read_all((disk.dir / "a.png").string()), "old a.png");
}

pid_t spawn_phong(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  std::string exe = PHONG_EXE;
  argv.push_back(exe.data());
  std::vector<std::string> copy = args;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  if (posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

TEST(CliOutputs, ARenderKilledAtAnyMomentLeavesTheOldImageOrTheCompleteNewOne) {
  fs::path dir = fs::path(::testing::TempDir()) / ("killed_renders_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::path out = dir / "out.png";
  // The old image: a valid PNG of another size, so old and new are told apart.
  ASSERT_EQ(run_phong("render -q -o " + out.string() + " --size 64x36 --samples 1").exit_code, 0);
  std::string old_bytes = read_all(out.string());
  int left_temporaries = 0, replaced = 0;
  for (int delay_ms = 0; delay_ms <= 600; delay_ms += 50) {
    pid_t pid =
        spawn_phong({"render", "-q", "-o", out.string(), "--size", "1280x720", "--samples", "1"});
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    kill(pid, SIGKILL);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    std::string now = read_all(out.string());
    if (now != old_bytes) {
      auto image = read_png(out);
      ASSERT_TRUE(image) << "after a kill at " << delay_ms << " ms: " << image.error().message;
      EXPECT_EQ(image.value().width, 1280);
      ++replaced;
      old_bytes = now;
    }
    for (const std::string& name : names_in(dir))
      if (name != "out.png") {
        EXPECT_EQ(name.rfind("out.png.tmp-" + std::to_string(pid) + "-", 0), 0u) << name;
        ++left_temporaries;
        fs::remove(dir / name);
      }
  }
  // Where the kills land depends on the machine; what is asserted above holds for all of them.
  RecordProperty("kills_that_left_a_temporary", left_temporaries);
  RecordProperty("runs_that_finished", replaced);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace phong::test
