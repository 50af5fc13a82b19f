// The OpenGL reference tool beside phong, as the README has a user compare them.
#include <gtest/gtest.h>

#include <unistd.h>

#include "cli_support.hpp"

#include <filesystem>
#include <string>

namespace phong::test {
namespace {

namespace fs = std::filesystem;

fs::path temp(const std::string& name) {
  return fs::path(::testing::TempDir()) / ("phong-gl-" + std::to_string(::getpid()) + "-" + name);
}

const std::string kScene = std::string(PHONG_EXAMPLES_DIR) + "/cube-on-floor.json";  // 4 samples

TEST(GlReferenceCli, TheReadmesComparisonPasses) {
  // README: phong_gl_reference scene.json -o gl.png; phong render scene.json --samples 1 -o
  // out.png; phong compare gl.png out.png --background 0,0,0.
  const fs::path gl = temp("gl.png"), ours = temp("out.png");
  RunResult r = run_program(PHONG_GL_REFERENCE_EXE, kScene + " -o " + gl.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_phong("render -q " + kScene + " --samples 1 -o " + ours.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_phong("compare " + gl.string() + " " + ours.string() + " --background 0,0,0");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("pass"), std::string::npos) << r.out;
}

TEST(GlReferenceCli, SaysWhenItDrawsFewerSamplesThanTheScene) {
  const fs::path gl = temp("gl_note.png");
  RunResult r = run_program(PHONG_GL_REFERENCE_EXE, kScene + " -o " + gl.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("the scene asks for 4 samples; this draws 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--samples 1"), std::string::npos) << r.err;
  // Asked for its samples, it says nothing.
  r = run_program(PHONG_GL_REFERENCE_EXE, kScene + " -o " + gl.string() + " --samples 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
}

}  // namespace
}  // namespace phong::test
