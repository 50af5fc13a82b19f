#include "obj_numbers.hpp"

#include "phong/mesh/load.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <string>

namespace phong::mesh_detail {
namespace {

void expect_same_float(const std::string& text) {
  const std::optional<float> quick = parse_obj_float(text), exact = parse_float(text);
  ASSERT_EQ(quick.has_value(), exact.has_value()) << text;
  if (quick) {
    EXPECT_EQ(std::bit_cast<std::uint32_t>(*quick), std::bit_cast<std::uint32_t>(*exact)) << text;
  }
}

TEST(ObjNumbers, PlainDecimalsReadAsParseFloatReadsThem) {
  std::mt19937_64 random(36);
  for (int i = 0; i < 200000; ++i) {
    const int whole = int(random() % 12), fraction = int(random() % 18);
    std::string text = random() % 2 ? "-" : "";
    for (int d = 0; d < std::max(whole, 1); ++d) text += char('0' + random() % 10);
    if (fraction > 0) text += '.';
    for (int d = 0; d < fraction; ++d) text += char('0' + random() % 10);
    expect_same_float(text);
  }
}

TEST(ObjNumbers, EdgesOfTheFastPathReadAsParseFloatReadsThem) {
  // Halfway and near-halfway cases between floats (the decimal to double to float rounding),
  // 2^53 and past it, 19 and 20 digits, and spellings the fast path leaves to parse_float.
  for (const char* text : {"0",
                           "-0",
                           "0.0",
                           "-0.0",
                           "1",
                           "0.1",
                           "0.2",
                           "0.3",
                           "16777217",
                           "16777219",
                           "0.30000001192092896",
                           "0.300000011920928955078125",
                           "1.00000005960464477539",
                           "1.0000000596046447753906",
                           "3.4028234663852886e38",
                           "9007199254740992",
                           "9007199254740993",
                           "900719925474099.3",
                           "1234567890123456789",
                           "12345678901234567890",
                           "0.0000000000000000001",
                           "0.00000000000000000001",
                           "1.",
                           ".5",
                           "-.5",
                           "+1",
                           "+-1",
                           "--1",
                           "1e3",
                           "1E-3",
                           "0x10",
                           "inf",
                           "-nan",
                           "1.5x",
                           "",
                           "-",
                           "."})
    expect_same_float(text);
}

TEST(ObjNumbers, PlainIntegersReadAsParseIntegerReadsThem) {
  for (const char* text : {"0", "-0", "7", "-7", "007", "123456789012345678", "-123456789012345678",
                           "1234567890123456789", "9223372036854775807", "9223372036854775808",
                           "+7", "-", "", "7a", "--7", "1.0"}) {
    const std::optional<std::int64_t> quick = parse_obj_integer(text), exact = parse_integer(text);
    ASSERT_EQ(quick.has_value(), exact.has_value()) << text;
    if (quick) {
      EXPECT_EQ(*quick, *exact) << text;
    }
  }
}

}  // namespace
}  // namespace phong::mesh_detail

namespace phong {
namespace {

// An OBJ's v and f lines spelt plainly are read without tokens; spelt otherwise (a leading
// blank, a + sign, an exponent), token by token. Both readings give the same mesh.
std::string spelt_otherwise(const std::string& obj) {
  std::string out;
  std::size_t start = 0;
  while (start < obj.size()) {
    std::size_t end = obj.find('\n', start);
    std::string line = obj.substr(start, end - start);
    start = end + 1;
    if (line.starts_with("v ") || line.starts_with("f ")) line = " " + line;
    out += line + "\n";
  }
  return out;
}

void expect_same_mesh(const std::string& obj) {
  auto plain = parse_obj(obj, "plain.obj", std::nullopt);
  auto other = parse_obj(spelt_otherwise(obj), "plain.obj", std::nullopt);
  ASSERT_EQ(bool(plain), bool(other));
  if (!plain) {
    // The same message, the column one further right for the leading blank.
    const std::string& message = plain.error().message;
    const std::size_t line_end = message.find(':', message.find(':') + 1) + 1;
    const std::size_t column_end = message.find(':', line_end);
    const std::string column = message.substr(line_end, column_end - line_end);
    EXPECT_EQ(message.substr(0, line_end) + std::to_string(std::stoi(column) + 1) +
                  message.substr(column_end),
              other.error().message);
    return;
  }
  const TriangleMesh &a = plain.value().mesh, &b = other.value().mesh;
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.uvs, b.uvs);
  EXPECT_EQ(a.colors, b.colors);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.triangle_materials, b.triangle_materials);
  EXPECT_EQ(a.materials.size(), b.materials.size());
  EXPECT_EQ(plain.value().warnings, other.value().warnings);
}

TEST(ObjPlainLines, ReadTheSameMeshAsTokens) {
  const std::string positions = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\n";
  const std::string uvs_normals = "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\nvn 0 1 0\n";
  for (const char* faces :
       {"f 1 2 3 4\nf 1 2 5\nf -5 -4 -1\n",                             // positions only
        "f 1/1 2/2 3/3\nf 1/2 3/3 4/1\n",                               // a uv seam at 1
        "f 1//1 2//1 3//1\nf 1//2 3//1 5//2\n",                         // normals, two at 1
        "f 1/1/1 2/2/1 3/3/1 4/1/2\nf 1/1/1 4/1/2 5/2/2\n",             // all three
        "f 1//1 2//1 3//1\nf 1 3 5\n",                                  // normals dropped
        "f 1//1 2//1 3//1\nf 1/1 3/2 5/3\nusemtl m\nf 1 2 5\n",         // and a material
        "f 1 2 3/\nf 1 2 3//\nf 1 2 6\n", "f 1 2\n", "f 1 2 3 # c\n"})  // odd and bad
    expect_same_mesh(positions + uvs_normals + faces);
}

TEST(ObjPlainLines, RefuseWhatTokensRefuseWithTheSamePlace) {
  auto r = parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "bad.obj", std::nullopt);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "bad.obj:4:7: vertex index 4 out of range (3 vertices so far)");
  r = parse_obj("v 0 0 0\nv 1 0x1 0\n", "bad.obj", std::nullopt);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "bad.obj:2:5: \"0x1\" is not a finite number");
}

}  // namespace
}  // namespace phong
