// phong render, explain and validate as a user runs them, on the built-in scene, real model
// files (glmark2-data, assimp-testmodels) and a golden image.
#include <gtest/gtest.h>

#include <unistd.h>

#include "cli_support.hpp"
#include "phong/frontend/render_overrides.hpp"
#include "phong/image/image.hpp"
#include "support/base64.hpp"
#include "support/openexr_read_back.hpp"

#include <ImfChannelList.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <utility>

namespace phong::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Names carry the process id: two checkouts testing at once on one machine share TempDir().
fs::path temp(const std::string& name) {
  return fs::path(::testing::TempDir()) / ("phong-" + std::to_string(::getpid()) + "-" + name);
}

std::string write_scene(const std::string& name, const std::string& text) {
  fs::path p = temp(name);
  std::ofstream(p) << text;
  return p.string();
}

TEST(CliRender, WritesTheBuiltInSceneAndASummaryLine) {
  fs::path out = temp("default.png");
  fs::remove(out);
  RunResult r = run_phong("render -o " + out.string() + " --size 160x90");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto image = read_png(out);
  ASSERT_TRUE(image) << image.error().message;
  EXPECT_EQ(image.value().width, 160);
  EXPECT_EQ(image.value().height, 90);
  EXPECT_NE(r.err.find("triangles"), std::string::npos) << r.err;
}

TEST(CliRender, WritesTheSameBytesForEveryThreadCount) {
  std::string reference;
  for (int threads : {1, 2, 3, 8}) {
    fs::path out = temp("threads_" + std::to_string(threads) + ".png");
    RunResult r = run_phong("render -q -o " + out.string() + " --size 320x180 --threads " +
                            std::to_string(threads));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::string bytes = read_all(out.string());
    ASSERT_FALSE(bytes.empty());
    if (reference.empty()) reference = bytes;
    EXPECT_EQ(bytes, reference) << threads << " threads";
  }
}

TEST(CliRender, WritesEachRequestedTermBesideTheImage) {
  fs::path out = temp("terms.png");
  RunResult r = run_phong("render -q -o " + out.string() +
                          " --size 64x36 --aov emissive,ambient,diffuse,specular,normal,depth");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* term : {"emissive", "ambient", "diffuse", "specular", "normal", "depth"})
    EXPECT_TRUE(fs::exists(temp(std::string("terms.") + term + ".png"))) << term;
}

// A glTF asset placing one unit square (in z = 0, facing +z) twice, at x = -0.8 and x = 0.8.
std::string square_placed_twice() {
  const float xyz[] = {-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0.5f, 0.5f, 0, -0.5f, 0.5f, 0};
  const std::uint16_t indices[] = {0, 1, 2, 0, 2, 3};
  std::vector<std::uint8_t> bin(sizeof xyz + sizeof indices);
  std::memcpy(bin.data(), xyz, sizeof xyz);
  std::memcpy(bin.data() + sizeof xyz, indices, sizeof indices);
  const json asset = {
      {"asset", {{"version", "2.0"}}},
      {"buffers",
       {{{"byteLength", bin.size()},
         {"uri", "data:application/octet-stream;base64," + base64(bin)}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteLength", sizeof xyz}},
        {{"buffer", 0}, {"byteOffset", sizeof xyz}, {"byteLength", sizeof indices}}}},
      {"accessors",
       {{{"bufferView", 0},
         {"componentType", 5126},
         {"type", "VEC3"},
         {"count", 4},
         {"min", {-0.5, -0.5, 0}},
         {"max", {0.5, 0.5, 0}}},
        {{"bufferView", 1}, {"componentType", 5123}, {"type", "SCALAR"}, {"count", 6}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
      {"nodes",
       {{{"mesh", 0}, {"translation", {-0.8, 0, 0}}}, {{"mesh", 0}, {"translation", {0.8, 0, 0}}}}},
      {"scenes", {{{"nodes", {0, 1}}}}}};
  return asset.dump();
}

// The glTF's two placements of its square are one object and two instances; the scene's plane
// is the next object and instance. 80 x 60 pixels of 0.05 world units, pixel (x, y) centred at
// ((x - 39.5) / 20, (29.5 - y) / 20).
TEST(CliRender, WritesIdsAsUintExrChannelsNumberingInstances) {
  const std::string gltf = write_scene("twice.gltf", square_placed_twice());
  const std::string scene = write_scene("ids.json", R"({
    "image": {"width": 80, "height": 60},
    "camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "projection": "orthographic",
               "ortho_height": 3},
    "materials": {"red": {"diffuse": [0.8, 0.1, 0.1]}},
    "lights": [{"type": "directional", "direction": [0, 0, -1]}],
    "objects": [{"mesh": ")" + gltf + R"("},
                {"primitive": "plane", "size": 0.6, "material": "red",
                 "transform": {"rotate_deg": [90, 0, 0], "translate": [0, 1.1, 0]}}]})");
  const fs::path out = temp("ids.exr");
  RunResult r = run_phong("render -q " + scene + " --aov object_id,instance_id,material_id -o " +
                          out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto ids = [&](const char* name) {
    const ExrIdReadBack back = read_ids_with_openexr(temp(std::string("ids.") + name + ".exr"));
    const Imf::Channel* channel = back.header.channels().findChannel("id");
    EXPECT_TRUE(channel && channel->type == Imf::UINT) << name;
    EXPECT_EQ(back.image.width, 80);
    return back.image;
  };
  const IdImage objects = ids("object_id"), instances = ids("instance_id"),
                materials = ids("material_id");
  // The left square, the right one, the plane, the background.
  const int xs[] = {24, 56, 40, 40}, ys[] = {30, 30, 7, 30};
  const std::uint32_t object_of[] = {1, 1, 2, 0}, instance_of[] = {1, 2, 3, 0};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(objects.at(xs[i], ys[i]), object_of[i]) << i;
    EXPECT_EQ(instances.at(xs[i], ys[i]), instance_of[i]) << i;
  }
  EXPECT_EQ(materials.at(24, 30), materials.at(56, 30));  // one mesh, one material
  EXPECT_NE(materials.at(24, 30), materials.at(40, 7));
  EXPECT_NE(materials.at(40, 7), 0u);
  EXPECT_EQ(materials.at(40, 30), 0u);

  // A PNG holds no 32-bit whole numbers: there the id image is a mask of what was drawn.
  const fs::path png = temp("ids.png");
  ASSERT_EQ(run_phong("render -q " + scene + " --aov instance_id -o " + png.string()).exit_code, 0);
  auto mask = read_png(temp("ids.instance_id.png"));
  ASSERT_TRUE(mask) << mask.error().message;
  EXPECT_EQ(mask.value().at(56, 30).r, 1.0f);
  EXPECT_EQ(mask.value().at(40, 30).r, 0.0f);
}

bool is_jpeg_file(const std::string& bytes) {
  return bytes.size() > 4 && bytes.compare(0, 3, "\xff\xd8\xff") == 0 &&
         bytes.compare(bytes.size() - 2, 2, "\xff\xd9") == 0;
}

TEST(CliRender, WritesJpegWithItsAovsAndAQualityThatSetsItsSize) {
  fs::path fine = temp("fine.jpg"), coarse = temp("coarse.jpeg");
  RunResult r =
      run_phong("render -q --size 160x90 -o " + fine.string() + " --quality 95 --aov diffuse");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  RunResult c = run_phong("render -q --size 160x90 -o " + coarse.string() + " --quality 20");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const std::string fine_bytes = read_all(fine.string()), coarse_bytes = read_all(coarse.string());
  EXPECT_TRUE(is_jpeg_file(fine_bytes));
  EXPECT_TRUE(is_jpeg_file(coarse_bytes));
  EXPECT_TRUE(is_jpeg_file(read_all(temp("fine.diffuse.jpg").string())));
  EXPECT_LT(coarse_bytes.size() * 2, fine_bytes.size());
  const std::pair<const char*, const char*> refused[] = {
      {"render -o x.png --quality 80", "--quality is for JPEG: \"x.png\" is not .jpg or .jpeg"},
      {"render -o x.jpg --16bit", "--16bit is for PNG: \"x.jpg\" is JPEG, which is 8-bit"},
      {"render -o x.jpg --quality 0", "--quality"},
      {"render -o x.jpg --quality 101", "--quality"}};
  for (const auto& [args, message] : refused) {
    RunResult bad = run_phong(args);
    EXPECT_EQ(bad.exit_code, 2) << args << ": " << bad.err;
    EXPECT_NE(bad.err.find(message), std::string::npos) << args << ": " << bad.err;
  }
}

TEST(CliRender, WritesAPngToStandardOutputForAPipe) {
  fs::path file = temp("piped_reference.png");
  RunResult to_file = run_phong("render -q --size 64x36 --samples 1 -o " + file.string());
  ASSERT_EQ(to_file.exit_code, 0) << to_file.err;
  RunResult piped = run_phong("render --size 64x36 --samples 1 -o -");
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(piped.out, read_all(file.string())) << "the same PNG as -o FILE";
  EXPECT_NE(piped.err.find("phong: wrote standard output: 64x36"), std::string::npos) << piped.err;
  RunResult aovs = run_phong("render -o - --aov diffuse");
  EXPECT_EQ(aovs.exit_code, 2) << aovs.err;
  EXPECT_NE(aovs.err.find("-o - names no file"), std::string::npos) << aovs.err;
}

TEST(CliRender, WritesFloatExr) {
  fs::path out = temp("float.exr");
  RunResult r = run_phong("render -q -o " + out.string() + " --size 64x36");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string bytes = read_all(out.string());
  ASSERT_GE(bytes.size(), 4u);
  EXPECT_EQ(bytes.substr(0, 4), std::string("\x76\x2f\x31\x01", 4));  // OpenEXR magic
}

// The command's EXR, read by OpenEXR (not by phong), holds the frame its PNG is made from: the
// PNG's bytes are the 8-bit rule applied to the float pixels. With one sample per pixel only:
// the lighting's clamp (on for PNG, off for EXR) acts on each sample's colour, which the 8-bit
// rule clamps anyway, but with several samples an edge pixel's mean of clamped samples is not
// the clamped mean.
TEST(CliRender, WritesTheFloatFrameThePngIsRoundedFrom) {
  const int width = 200, height = 113;  // 113 lines: seven whole 16-line chunks and one of 1
  const std::string size =
      " --samples 1 --size " + std::to_string(width) + "x" + std::to_string(height);
  fs::path exr = temp("frame.exr"), png = temp("frame.png");
  for (const fs::path& out : {exr, png}) {
    RunResult r = run_phong("render -q -o " + out.string() + size);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const Image frame = read_back_with_openexr(exr).image;
  ASSERT_EQ(frame.width, width);
  ASSERT_EQ(frame.height, height);
  auto rounded = read_png(png);
  ASSERT_TRUE(rounded) << rounded.error().message;
  int drawn = 0, mismatches = 0;
  const Color corner = frame.pixels[0];  // the background, above the floor
  for (std::size_t i = 0; i < frame.pixels.size(); ++i) {
    const Color& p = rounded.value().pixels[i];
    const Color& v = frame.pixels[i];
    drawn += v.r != corner.r || v.g != corner.g || v.b != corner.b ? 1 : 0;
    for (auto [exr_value, png_value] : {std::pair{v.r, p.r}, {v.g, p.g}, {v.b, p.b}})
      if (int(std::lround(png_value * 255)) != int(to_unorm8(exr_value))) ++mismatches;
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(drawn, width * height / 4);  // a frame, not a blank
}

TEST(CliRender, RefusesAnOutputItCouldNotWriteBeforeRendering) {
  // A frame that would take minutes: the only way out with exit 2 is the check before the
  // render (a write that fails after it exits 1).
  const fs::path missing = temp("no_such_folder");
  fs::path out = missing / "out.png";
  RunResult r = run_phong("render -q -o " + out.string() + " --size 8192x8192 --samples 64");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "phong: -o: cannot write \"" + out.string() + "\": " + missing.string() +
                       ": No such file or directory\n");
  EXPECT_FALSE(fs::exists(missing));
  // A file where the folder should be.
  const fs::path file = temp("a_file");
  std::ofstream(file) << "x";
  r = run_phong("render -q -o " + (file / "out.png").string() + " --size 32x32");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(file.string() + ": Not a directory"), std::string::npos) << r.err;
}

TEST(CliRender, DrawsWithTheThreadsTheSystemGivesWhenItRefusesMore) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "the sanitizers' shadow memory needs more address space than the limit leaves";
#else
  // 600 threads' stacks (8 MiB each, set here so that no other default lets them all fit) do
  // not fit in 4 GB of address space: std::thread throws after a few hundred, which ended the
  // process with SIGABRT.
  const fs::path few = temp("threads_limited.png"), one = temp("threads_one.png");
  RunResult r =
      run_program("bash", "-c 'ulimit -s 8192; ulimit -v 4000000; exec " + std::string(PHONG_EXE) +
                              " render -q --threads 600 --size 96x64 -o " + few.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_phong("render -q --threads 1 --size 96x64 -o " + one.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream a(few, std::ios::binary), b(one, std::ios::binary);
  const std::string bytes_a{std::istreambuf_iterator<char>(a), {}};
  const std::string bytes_b{std::istreambuf_iterator<char>(b), {}};
  EXPECT_FALSE(bytes_a.empty());
  EXPECT_EQ(bytes_a, bytes_b) << "the image depends on how many threads started";
#endif
}

TEST(CliRender, RejectsBadArgumentsWithExitTwo) {
  for (const char* args :
       {"render -o x.bmp", "render -o x.png --size 10by10", "render -o x.png --aov shadows",
        "render -o x.png --samples 0", "render -o x.png --size 100000x100000"}) {
    RunResult r = run_phong(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
}

// --size, --samples and --shading are checked by the library (check_render_overrides), as
// Python's keyword arguments and the page's are: the same message, word for word, in every
// command that takes them.
TEST(CliRender, SizeSamplesAndShadingGiveTheLibrarysMessage) {
  struct Case {
    const char* flags;
    RenderOverrides overrides;
  };
  auto sized = [](std::int64_t w, std::int64_t h) {
    RenderOverrides o;
    o.width = w;
    o.height = h;
    return o;
  };
  RenderOverrides no_samples, many_samples, toon;
  no_samples.samples = 0;
  many_samples.samples = 65;
  toon.shading = "toon";
  const Case cases[] = {{"--size 0x10", sized(0, 10)},
                        {"--size 10x65537", sized(10, 65537)},
                        {"--size 99999999999x10", sized(99999999999, 10)},
                        {"--samples 0", no_samples},
                        {"--samples 65", many_samples},
                        {"--shading toon", toon}};
  for (const Case& c : cases) {
    auto expected = check_render_overrides(c.overrides);
    ASSERT_TRUE(expected.has_value()) << c.flags;
    for (const char* command :
         {"render -o x.png", "explain 1 1", "sweep --vary /image/samples=1:2:2 -o x.png"}) {
      RunResult r = run_phong(std::string(command) + " " + c.flags);
      EXPECT_EQ(r.exit_code, 2) << command << " " << c.flags;
      EXPECT_EQ(r.err, "phong: " + expected->message + "\n") << command << " " << c.flags;
    }
  }
  EXPECT_EQ(run_phong("render -o x.png --size 0x10").err,
            "phong: width: 0 is outside [1, 65536]\n");
  // Not WxH at all: the command line's own syntax, its own message.
  EXPECT_EQ(run_phong("render -o x.png --size 10by10").err,
            "phong: --size: \"10by10\" is not WxH, e.g. 1920x1080\n");
  // Over the pixel limit: the scene file's message, with the flag that raises the limit.
  EXPECT_EQ(run_phong("render -o x.png --size 10000x10000").err,
            "phong: 10000x10000 is more than the limit of 67108864 pixels (raise it with "
            "--max-pixels)\n");
}

TEST(CliRender, RendersTheStanfordBunnyWithASaneCoverage) {
  std::string scene = write_scene("bunny.json", R"({
    "image": {"width": 320, "height": 240, "background": [0, 0, 0]},
    "camera": {"eye": [0, 0.5, 3.6], "target": [0, 0, 0], "fov_y_deg": 35},
    "lighting": {"global_ambient": [0.2, 0.2, 0.2]},
    "lights": [{"type": "point", "position": [2, 3, 3]}],
    "objects": [{"mesh": ")" + std::string(PHONG_BUNNY_OBJ) +
                                                    R"("}]})");
  fs::path out = temp("bunny.png");
  RunResult r = run_phong("render -q " + scene + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto image = read_png(out);
  ASSERT_TRUE(image);
  std::size_t covered = 0;
  for (const Color& c : image.value().pixels) covered += (c.r + c.g + c.b) > 0;
  double share = double(covered) / double(image.value().pixels.size());
  // The bunny fills roughly half of this frame: not empty, not a full-screen smear.
  EXPECT_GT(share, 0.25);
  EXPECT_LT(share, 0.75);
}

// Every OBJ, PLY and STL file in assimp's test models, good and malformed: phong loads it or
// says why, with exit 2 and the file's name; it never crashes or hangs.
TEST(CliModels, EveryAssimpTestModelLoadsOrIsRejectedWithAMessage) {
  int files = 0, rejected = 0;
  for (const auto& entry : fs::recursive_directory_iterator(PHONG_ASSIMP_MODELS)) {
    std::string ext = entry.path().extension().string();
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".obj" && ext != ".ply" && ext != ".stl") continue;
    ++files;
    std::string scene =
        write_scene("model.json", "{\"objects\": [{\"mesh\": \"" + entry.path().string() + "\"}]}");
    RunResult r = run_phong("validate " + scene);
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 2) << entry.path() << ": " << r.exit_code;
    if (r.exit_code == 2) {
      ++rejected;
      EXPECT_NE(r.err.find(entry.path().filename().string()), std::string::npos) << r.err;
    }
  }
  EXPECT_GE(files, 40);
  EXPECT_GE(rejected, 10);
}

TEST(CliModels, RejectsTheKnownMalformedFiles) {
  for (const char* file : {"OBJ/box_UTF16BE.obj", "invalid/empty.obj", "invalid/malformed.obj",
                           "invalid/malformed2.obj", "invalid/empty.ply", "PLY/pond.0.ply"}) {
    std::string scene = write_scene("bad.json", std::string("{\"objects\": [{\"mesh\": \"") +
                                                    PHONG_ASSIMP_MODELS + "/" + file + "\"}]}");
    RunResult r = run_phong("render -q " + scene + " -o " + temp("bad.png").string());
    EXPECT_EQ(r.exit_code, 2) << file;
    EXPECT_FALSE(fs::exists(temp("bad.png"))) << file;
  }
}

TEST(CliModels, LoadsTheGoodOnes) {
  for (const char* file :
       {"OBJ/spider.obj", "OBJ/concave_polygon.obj", "OBJ/cube_with_vertexcolors.obj",
        "PLY/cube_binary.ply", "PLY/float-color.ply", "STL/Spider_binary.stl",
        "STL/triangle_with_two_solids.stl"}) {
    std::string scene = write_scene("good.json", std::string("{\"objects\": [{\"mesh\": \"") +
                                                     PHONG_ASSIMP_MODELS + "/" + file + "\"}]}");
    RunResult r = run_phong("validate " + scene);
    EXPECT_EQ(r.exit_code, 0) << file << ": " << r.err;
  }
}

TEST(CliExplain, ProbesAPixelOfTheBuiltInScene) {
  RunResult r = run_phong("explain 480 280 --shading gouraud --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_TRUE(j["covered"].get<bool>());
  EXPECT_EQ(j["object_source"], "primitive teapot");
  EXPECT_EQ(j["gouraud"]["vertex_colors"].size(), 3u);
  double sum = 0;
  for (const auto& b : j["barycentric"]) sum += b.get<double>();
  EXPECT_NEAR(sum, 1.0, 1e-6);
  EXPECT_EQ(j["lighting"]["lights"].size(), 4u);
}

TEST(CliExplain, AgreesWithTheRenderedPixel) {
  fs::path out = temp("probe.png");
  ASSERT_EQ(run_phong("render -q -o " + out.string() + " --samples 1").exit_code, 0);
  auto image = read_png(out);
  ASSERT_TRUE(image);
  json j = json::parse(run_phong("explain 480 220 --json").out);
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(to_unorm8(image.value().at(480, 220)[std::size_t(k)]),
              to_unorm8(j["pixel_color"][k].get<float>()));
}

TEST(CliExplain, ReportsTheBackground) {
  RunResult r = run_phong("explain 5 5 --json");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_FALSE(json::parse(r.out)["covered"].get<bool>());
  EXPECT_EQ(run_phong("explain 5 99999").exit_code, 2);
}

TEST(CliValidate, PrintsCountsForTheBuiltInScene) {
  RunResult r = run_phong("validate");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("lights: 4"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("total: "), std::string::npos);
}

// Every model of assimp-testmodels whose MTL names a map is drawn with it: the pictures load
// (no warning that a material's own colour is used), and the image centre shows a texel.
TEST(TexturedModels, EveryTexturedObjOfAssimpTestmodelsDrawsItsMaps) {
  std::vector<std::string> textured;
  for (const auto& entry : fs::directory_iterator(fs::path(PHONG_ASSIMP_MODELS) / "OBJ")) {
    if (entry.path().extension() != ".obj") continue;
    fs::path mtl = entry.path();
    mtl.replace_extension(".mtl");
    if (!fs::exists(mtl) || read_all(mtl.string()).find("map_K") == std::string::npos) continue;
    textured.push_back(entry.path().filename().string());
    const std::string model = "'" + entry.path().string() + "'";
    const auto run = run_phong("render -o " + temp("textured_model.png").string() + " " + model +
                               " --size 160x120");
    ASSERT_EQ(run.exit_code, 0) << model << ": " << run.err;
    EXPECT_EQ(run.err.find("own colour is used"), std::string::npos) << model << ": " << run.err;
    const auto centre = run_phong("explain " + model + " 80 60 --size 160x120 --json");
    ASSERT_EQ(centre.exit_code, 0) << centre.err;
    const json j = json::parse(centre.out);
    EXPECT_TRUE(j.contains("diffuse_map")) << model << ": " << centre.out;
  }
  EXPECT_NE(std::find(textured.begin(), textured.end(), "spider.obj"), textured.end());
}

// Golden images: the built-in scene, textured primitives (tests/scenes/textured_primitives.json:
// every primitive's uvs, trilinear and repeated maps) and the textured model of
// assimp-testmodels (spider.obj, its MTL's map_Kd JPEGs named with Windows separators), and
// glTF assets of it: the textured box as a .glb, the 2CylinderEngine, and the
// KHR_texture_transform test (offsets, rotation, scale: every arrow on its green marker).
// Tolerance: 99.9% of channels within 1/255 and none over 2/255, for compilers and libm versions
// that round the last float bit differently. Regenerate with scripts/regenerate-goldens.sh after
// an intended change, and look at them.
struct GoldenCase {
  const char* golden;
  std::string arguments;
};

std::vector<GoldenCase> golden_cases() {
  return {
      {"builtin_320x180.png", "--size 320x180"},
      {"textured_primitives_320x180.png",
       std::string(PHONG_TEST_SCENES) + "/textured_primitives.json"},
      {"spider_320x240.png", std::string(PHONG_ASSIMP_MODELS) + "/OBJ/spider.obj --size 320x240"},
      {"box_textured_glb_320x240.png",
       std::string(PHONG_ASSIMP_MODELS) +
           "/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb --size 320x240"},
      {"two_cylinder_engine_320x240.png",
       std::string(PHONG_ASSIMP_MODELS) +
           "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb --size 320x240"},
      {"texture_transform_320x240.png",
       std::string(PHONG_ASSIMP_MODELS) +
           "/glTF2/textureTransform/TextureTransformTest.gltf --view front --size 320x240"}};
}

TEST(Golden, ImagesMatchTheirGoldenImages) {
  for (const GoldenCase& c : golden_cases()) {
    fs::path out = temp(std::string("golden_") + c.golden);
    const auto run = run_phong("render -q -o " + out.string() + " " + c.arguments);
    ASSERT_EQ(run.exit_code, 0) << c.golden;
    EXPECT_EQ(run.err.find("not applied"), std::string::npos) << run.err;
    auto got = read_png(out);
    auto want = read_png(std::string(PHONG_GOLDEN_DIR) + "/" + c.golden);
    ASSERT_TRUE(got && want) << c.golden;
    ASSERT_EQ(got.value().pixels.size(), want.value().pixels.size()) << c.golden;
    std::size_t within = 0, channels = 0;
    int worst = 0;
    for (std::size_t i = 0; i < got.value().pixels.size(); ++i)
      for (std::size_t k = 0; k < 3; ++k) {
        int d = std::abs(int(to_unorm8(got.value().pixels[i][k])) -
                         int(to_unorm8(want.value().pixels[i][k])));
        worst = std::max(worst, d);
        within += d <= 1;
        ++channels;
      }
    EXPECT_GE(double(within) / double(channels), 0.999) << c.golden;
    EXPECT_LE(worst, 2) << c.golden;
  }
}

}  // namespace
}  // namespace phong::test
