#include <gtest/gtest.h>

#include "cli_support.hpp"

#include <cstdlib>
#include <utility>

namespace phong::test {
namespace {

using nlohmann::json;

json run_json(const std::string& args) {
  RunResult r = run_phong(args);
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
  return json::parse(r.out);
}

TEST(CliLerp, ExtrapolatesTheNotesExample) {
  json j = run_json("lerp 1,0 4,1 2 --json");
  EXPECT_EQ(j["point"], json::parse("[7.0, 2.0]"));
}

TEST(CliLerp, AcceptsNegativeNumbersAndScalars) {
  json j = run_json("lerp -1 3 0.25 --json");
  EXPECT_DOUBLE_EQ(j["point"][0].get<double>(), 0.0);
  json k = run_json("lerp -1,-2,-3,-4 1,2,3,4 0.5 --json");
  EXPECT_EQ(k["point"], json::parse("[0.0, 0.0, 0.0, 0.0]"));
}

TEST(CliInverseLerp, GivesTheNotesClosestPointForTheOrigin) {
  json j = run_json("inverse-lerp 1,0 4,1 0,0 --json");
  EXPECT_NEAR(j["alpha"].get<double>(), -0.3, 1e-7);
  EXPECT_NEAR(j["closest"][0].get<double>(), 0.1, 1e-7);
  EXPECT_NEAR(j["closest"][1].get<double>(), -0.3, 1e-7);
}

TEST(CliInverseLerp, GivesOneThirdOnTheLine) {
  json j = run_json("inverse-lerp 1,0 4,1 2,0.3333333 --json");
  EXPECT_NEAR(j["alpha"].get<double>(), 1.0 / 3, 1e-7);
}

TEST(CliInverseLerp, ReportsAZeroLengthSegment) {
  RunResult r = run_phong("inverse-lerp 1,1 1,1 3,3 --json");
  EXPECT_EQ(r.exit_code, 0);
  json j = json::parse(r.out);
  EXPECT_EQ(j["alpha"], 0.0);
  EXPECT_TRUE(j.contains("degenerate"));
  EXPECT_NE(r.err.find("zero-length segment"), std::string::npos);
}

TEST(CliBarycentric, GivesCoordinatesThatSumToOne) {
  json j = run_json("barycentric 0,0 4,0 0,3 1,1 --json");
  double sum = 0;
  for (const auto& c : j["coords"]) sum += c.get<double>();
  EXPECT_NEAR(sum, 1.0, 1e-7);
  EXPECT_NEAR(j["coords"][1].get<double>(), 0.25, 1e-7);
  EXPECT_NEAR(j["coords"][2].get<double>(), 1.0 / 3, 1e-7);
  EXPECT_TRUE(j["inside"].get<bool>());
}

TEST(CliBarycentric, ProjectsAPointOffThePlane) {
  json j = run_json("barycentric 0,0,0 1,0,0 0,1,0 0.25,0.25,9 --json");
  EXPECT_NEAR(j["coords"][0].get<double>(), 0.5, 1e-7);
  EXPECT_NEAR(j["point"][2].get<double>(), 0.0, 1e-7);
}

TEST(CliUsage, ExitsTwoWithOneLineOnStderr) {
  for (const char* args : {"", "lerp 1,0 4,1", "frobnicate", "lerp 1,0 4,1,2 0.5",
                           "lerp 1,x 4,1 0.5", "lerp 1,0 4,1 nan", "shade --profile vulkan"}) {
    RunResult r = run_phong(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("phong: ", 0), 0u) << r.err;
  }
}

TEST(CliUsage, AMistypedCommandIsNamedWithTheNearestOne) {
  RunResult r = run_phong("rendr -o x.png");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "phong: \"rendr\" is not a command (did you mean render?); phong --help lists them\n");
  r = run_phong("xyzzy");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "phong: \"xyzzy\" is not a command; phong --help lists them\n");
}

TEST(CliUsage, CountsOfZeroOrLessAreNamedInAFewWords) {
  // CLI11's own check printed its range up to DBL_MAX, 309 digits.
  for (const auto& [args, what] :
       {std::pair{"render --turntable 0 -o x.png", "--turntable: \"0\""},
        std::pair{"render --max-pixels -3 -o x.png", "--max-pixels: \"-3\""},
        std::pair{"render --max-frames 1.5 --turntable 2 -o x.png", "--max-frames: \"1.5\""}}) {
    RunResult r = run_phong(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.err, std::string("phong: ") + what +
                         " is not a whole number of 1 or more (run with --help for usage)\n")
        << args;
  }
}

TEST(CliUsage, SixteenBitsWithAnExrIsRefused) {
  RunResult r = run_phong("render -q --16bit -o x.exr --size 8x8");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "phong: --16bit is for PNG: \"x.exr\" is EXR, which is float\n");
}

TEST(CliUsage, APhongSimdThatNamesNoTargetIsWarnedAbout) {
  RunResult r = run_phong("lerp 1,0 4,1 0.5");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err, "");
  setenv("PHONG_SIMD", "bogus", 1);
  r = run_phong("lerp 1,0 4,1 0.5");
  unsetenv("PHONG_SIMD");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err,
            "phong: warning: PHONG_SIMD=bogus names no SIMD target (scalar, sse4, avx2, avx512 or "
            "automatic): the widest this processor runs is used\n");
}

TEST(CliUsage, HelpOnEverySubcommandExitsZero) {
  for (const char* sub : {"", "lerp", "inverse-lerp", "barycentric", "shade"}) {
    RunResult r = run_phong(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub;
  }
}

TEST(CliShade, LambertAtSixtyDegreesIsOneHalf) {
  json j = run_json(scene_arg("plane_sixty_degrees.json") + " --json");
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(j["color"][i].get<double>(), 0.5, 1e-6);
  EXPECT_NEAR(j["lights"][0]["n_dot_l"].get<double>(), 0.5, 1e-6);
}

TEST(CliShade, InsideASpotWithExponentZeroTheDiffuseIsUnattenuated) {
  json j = run_json(scene_arg("spot_exponent_zero.json") + " --point 0,0,0 --json");
  EXPECT_NEAR(j["lights"][0]["diffuse"][0].get<double>(), 0.8, 1e-6);
  EXPECT_EQ(j["lights"][0]["SP"], 1.0);
}

TEST(CliShade, JustOutsideTheConeOnlyAmbientRemainsUnderNotesAndNothingUnderOpenGL) {
  // (2.4, 0, 0) is 30.96 degrees off the axis of a 30 degree cone 4 above the plane.
  std::string base = scene_arg("spot_exponent_zero.json") + " --point 2.4,0,0 --json";
  json notes = run_json(base + " --profile notes");
  EXPECT_EQ(notes["lights"][0]["SP"], 0.0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(notes["color"][i].get<double>(), 0.1, 1e-6);
  json opengl = run_json(base + " --profile opengl");
  for (int i = 0; i < 3; ++i) EXPECT_EQ(opengl["color"][i].get<double>(), 0.0);
}

TEST(CliShade, PrintsEveryTermInTheTable) {
  RunResult r = run_phong(scene_arg("spot_exponent_zero.json"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* term : {"emissive", "global ambient", "ambient", "diffuse", "specular",
                           "S = ", "SP = ", "l.n = ", "h.n = ", "sum", "colour"})
    EXPECT_NE(r.out.find(term), std::string::npos) << term;
}

TEST(CliShade, RunsOnTheBuiltInSceneWithNoArguments) {
  RunResult r = run_phong("shade");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("<built-in>"), std::string::npos);
}

TEST(CliShade, ReportsABadSceneFileWithItsPlaceAndExitsTwo) {
  RunResult r = run_phong("shade " + scene("../scenes_bad/cutoff_135.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/lights/0/cutoff_deg: 135 is outside [0,90] and is not 180"),
            std::string::npos)
      << r.err;
  RunResult missing = run_phong("shade no-such-scene.json");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("no-such-scene.json"), std::string::npos);
}

TEST(CliShade, RejectsAnUnknownMaterialNamingTheKnownOnes) {
  RunResult r = run_phong(scene_arg("plane_sixty_degrees.json") + " --material gold");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("white"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace phong::test
