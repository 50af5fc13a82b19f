// Every input the fuzzers ever found a problem with (fuzz/regressions/<reader>/), loaded the way
// a user's file is and checked against the exact message beside it (<input>.expected, where
// {file} stands for the input's path). A finding fixed once stays fixed.
#include "phong/image/image.hpp"
#include "phong/mesh/load.hpp"
#include "phong/scene/scene.hpp"
#include "phong/texture/texture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace phong {
namespace {

const std::filesystem::path kRegressions = PHONG_FUZZ_REGRESSIONS;

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The reader a user's file of this kind goes through; "loads" when it succeeds.
std::string outcome_of(const std::string& reader, const std::filesystem::path& input) {
  auto message = [](const auto& result) {
    return result ? std::string("loads") : result.error().message;
  };
  if (reader == "mesh") return message(load_mesh(input));
  if (reader == "mtl") return message(parse_mtl(read_text(input), input.string()));
  if (reader == "scene") return message(load_scene(input));
  if (reader == "png") return message(read_png(input));
  if (reader == "texture") return message(load_texture(input));
  return "unknown reader folder " + reader;
}

std::vector<std::filesystem::path> regression_inputs() {
  std::vector<std::filesystem::path> inputs;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kRegressions))
    if (entry.is_regular_file() && entry.path().extension() != ".expected")
      inputs.push_back(std::filesystem::relative(entry.path(), kRegressions));
  std::sort(inputs.begin(), inputs.end());
  return inputs;
}

class FuzzRegression : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(FuzzRegression, GivesTheExpectedOutcome) {
  const std::filesystem::path input = kRegressions / GetParam();
  const std::string reader = GetParam().begin()->string();
  std::string expected = read_text(input.string() + ".expected");
  while (!expected.empty() && (expected.back() == '\n' || expected.back() == '\r'))
    expected.pop_back();
  ASSERT_FALSE(expected.empty()) << "no " << input.string() << ".expected";
  for (auto at = expected.find("{file}"); at != std::string::npos; at = expected.find("{file}"))
    expected.replace(at, 6, input.string());
  EXPECT_EQ(outcome_of(reader, input), expected);
}

std::string test_name(const ::testing::TestParamInfo<std::filesystem::path>& info) {
  std::string name = info.param.string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Findings, FuzzRegression, ::testing::ValuesIn(regression_inputs()),
                         test_name);

}  // namespace
}  // namespace phong
