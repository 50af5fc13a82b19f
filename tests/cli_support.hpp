// Runs the phong executable the way a user does and captures what it prints.
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace phong::test {

struct RunResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// An empty folder for one test, TempDir/<suite>_<pid>/<name>: the pid keeps runs of the test
// binaries side by side apart.
inline std::filesystem::path fresh_test_dir(const std::string& suite, const std::string& name) {
  const std::filesystem::path p =
      std::filesystem::path(::testing::TempDir()) / (suite + "_" + std::to_string(getpid())) / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

inline std::string read_all(const std::string& path) {
  std::string text;
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    std::array<char, 4096> buffer;
    std::size_t n;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), f)) > 0) text.append(buffer.data(), n);
    std::fclose(f);
  }
  return text;
}

// args are passed through the shell: quote anything with spaces.
inline RunResult run_program(const std::string& program, const std::string& args) {
  static int counter = 0;
  // Tests run in parallel processes: the pid keeps their stderr files apart.
  std::string err_path = ::testing::TempDir() + "phong_stderr_" + std::to_string(getpid()) + "_" +
                         std::to_string(counter++);
  std::string command = program + " " + args + " 2>" + err_path + " </dev/null";
  RunResult r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    r.out.append(buffer.data(), n);
  int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = read_all(err_path);
  std::remove(err_path.c_str());
  return r;
}

inline RunResult run_phong(const std::string& args) { return run_program(PHONG_EXE, args); }

inline std::string scene(const std::string& name) {
  return std::string(PHONG_TEST_SCENES) + "/" + name;
}

inline std::string scene_arg(const std::string& name) { return "shade " + scene(name); }

}  // namespace phong::test
