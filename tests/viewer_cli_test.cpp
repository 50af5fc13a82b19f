// The command line as a model viewer driven by programs and people (issue 38): progress lines
// for programs, fitting the camera to an object, --confine over scene files, several models,
// overlays.
#include <gtest/gtest.h>

#include "cli_support.hpp"
#include "phong/image/image.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace phong::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path fresh_dir(const std::string& name) { return fresh_test_dir("viewer_cli", name); }

std::string model(const std::string& relative) {
  return std::string(PHONG_ASSIMP_MODELS) + "/" + relative;
}

// Every line of stderr, each of which must be one JSON object (what a program reading
// --progress json relies on).
std::vector<json> json_lines(const std::string& err) {
  std::vector<json> lines;
  std::istringstream in(err);
  std::string line;
  while (std::getline(in, line)) {
    json j = json::parse(line, nullptr, false);
    EXPECT_TRUE(j.is_object()) << "not a JSON object: " << line;
    if (j.is_object()) lines.push_back(j);
  }
  return lines;
}

TEST(CliProgress, JsonLinesCountTheTilesOfARenderUpToAll) {
  const fs::path dir = fresh_dir("progress_render");
  RunResult r = run_phong(std::string("render ") + PHONG_BUNNY_OBJ +
                          " --size 640x480 --progress json -q -o " + (dir / "b.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<json> lines = json_lines(r.err);
  ASSERT_FALSE(lines.empty()) << r.err;
  int last_done = -1;
  double last_seconds = -1;
  for (const json& j : lines) {
    EXPECT_EQ(j["progress"], "tiles") << j;
    EXPECT_EQ(j["total"], lines.back()["total"]) << j;
    EXPECT_GE(j["done"].get<int>(), last_done) << j;
    EXPECT_GE(j["seconds"].get<double>(), last_seconds) << j;
    EXPECT_FALSE(j.contains("frame")) << j;
    last_done = j["done"].get<int>();
    last_seconds = j["seconds"].get<double>();
  }
  EXPECT_GT(lines.back()["total"].get<int>(), 1);
  EXPECT_EQ(lines.back()["done"], lines.back()["total"]);
  EXPECT_TRUE(fs::exists(dir / "b.png"));
}

TEST(CliProgress, JsonLinesNameEachFrameOfASweepAndOfATurntableShard) {
  const fs::path dir = fresh_dir("progress_frames");
  RunResult sweep = run_phong(std::string("sweep ") + PHONG_BUNNY_OBJ +
                              " --size 64x48 --samples 1 --vary /materials/model/shininess=4:64:3"
                              " --progress json -o " +
                              (dir / "sheet.png").string());
  ASSERT_EQ(sweep.exit_code, 0) << sweep.err;
  // Without -q the summary line follows the JSON lines; a program skips what is not JSON.
  std::string json_part = sweep.err.substr(0, sweep.err.rfind("phong: wrote"));
  std::vector<json> lines = json_lines(json_part);
  ASSERT_EQ(lines.size(), 4u) << sweep.err;
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(lines[i]["progress"], "frames");
    EXPECT_EQ(lines[i]["done"], i);
    EXPECT_EQ(lines[i]["total"], 3);
    if (i == 0)
      EXPECT_FALSE(lines[i].contains("frame")) << "the first line says the work has begun";
    else
      EXPECT_EQ(lines[i]["frame"], i - 1);
  }

  RunResult shard = run_phong(std::string("render ") + PHONG_BUNNY_OBJ +
                              " --size 64x48 --samples 1 --turntable 4 --shard 1/2 --frames " +
                              (dir / "turn").string() + " --progress json -q");
  ASSERT_EQ(shard.exit_code, 0) << shard.err;
  lines = json_lines(shard.err);
  ASSERT_EQ(lines.size(), 3u) << shard.err;
  EXPECT_EQ(lines[1]["frame"], 1);
  EXPECT_EQ(lines[2]["frame"], 3);
  EXPECT_EQ(lines[2]["done"], 2);
  EXPECT_EQ(lines[2]["total"], 2);
}

TEST(CliProgress, NoneWritesNoProgressAndABadModeExitsTwoNamingTheOption) {
  const fs::path dir = fresh_dir("progress_none");
  RunResult r = run_phong(std::string("render ") + PHONG_BUNNY_OBJ +
                          " --size 64x48 --progress none -o " + (dir / "b.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find('{'), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("phong: wrote"), std::string::npos) << "the summary stays: " << r.err;

  RunResult bad = run_phong(std::string("render ") + PHONG_BUNNY_OBJ + " --progress xml -o " +
                            (dir / "x.png").string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--progress"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

// Covered pixels (not the black background) of an 8-bit image: their box, as shares of the
// image's width and height, and its centre in pixels.
struct Box {
  double width_share = 0, height_share = 0, centre_x = 0, centre_y = 0;
  bool touches_border = false;
};

Box covered_box(const Image& image) {
  int x0 = image.width, y0 = image.height, x1 = -1, y1 = -1;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Color c = image.at(x, y);
      if (to_unorm8(c.r) + to_unorm8(c.g) + to_unorm8(c.b) > 0)
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  Box b;
  if (x1 < 0) return b;
  b.width_share = double(x1 - x0 + 1) / image.width;
  b.height_share = double(y1 - y0 + 1) / image.height;
  b.centre_x = 0.5 * (x0 + x1 + 1);
  b.centre_y = 0.5 * (y0 + y1 + 1);
  b.touches_border = x0 == 0 || y0 == 0 || x1 == image.width - 1 || y1 == image.height - 1;
  return b;
}

// A black room with two things far apart: a small sphere on the left, the bunny (two units
// wide) far off on the right, and a camera that looks between them.
fs::path two_object_scene(const fs::path& dir, const std::string& camera_extra = "") {
  const fs::path scene = dir / "two.json";
  std::ofstream(scene) << R"({"image": {"width": 160, "height": 120, "background": [0, 0, 0]},
  "camera": {"eye": [0, 2, 12], "target": [0, 0, 0], "fov_y_deg": 40)"
                       << camera_extra << R"(},
  "lights": [{"type": "directional", "direction": [0, -0.5, -1], "diffuse": [1, 1, 1]}],
  "materials": {"grey": {"diffuse": [0.6, 0.6, 0.6], "ambient": [0.3, 0.3, 0.3]}},
  "objects": [{"primitive": "sphere", "radius": 0.3, "material": "grey",
               "transform": {"translate": [-4, 0, 0]}},
              {"mesh": ")"
                       << PHONG_BUNNY_OBJ << R"(", "material": "grey",
               "transform": {"translate": [6, 1, -3]}}]})";
  return scene;
}

json camera_of(const std::string& args) {
  RunResult r = run_phong("validate " + args + " --json");
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
  return json::parse(r.out, nullptr, false)["camera"];
}

Vec3 vec3_of(const json& j) { return {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()}; }

TEST(CliFit, FitsTheCameraToOneObjectKeepingItsDirection) {
  const fs::path dir = fresh_dir("fit");
  const std::string scene = two_object_scene(dir).string();
  const json before = camera_of(scene);
  for (const std::string object : {"0", "1", "bunny.obj"}) {
    SCOPED_TRACE(object);
    const fs::path out = dir / ("fit_" + object + ".png");
    RunResult r = run_phong("render " + scene + " --fit " + object + " -q -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    auto image = read_png(out);
    ASSERT_TRUE(image);
    const Box box = covered_box(image.value());
    // Framed as a model is: the larger side at most, and close to, 85% of the image.
    EXPECT_FALSE(box.touches_border);
    EXPECT_LE(std::max(box.width_share, box.height_share), 0.87);
    EXPECT_GE(std::max(box.width_share, box.height_share), 0.6);
    EXPECT_NEAR(box.centre_x, 80, 12);
    EXPECT_NEAR(box.centre_y, 60, 12);

    const json after = camera_of(scene + " --fit " + object);
    const Vec3 was = normalize_or_zero(vec3_of(before["eye"]) - vec3_of(before["target"]));
    const Vec3 is = normalize_or_zero(vec3_of(after["eye"]) - vec3_of(after["target"]));
    EXPECT_GT(dot(was, is), 0.99999f) << "the view direction is kept";
    EXPECT_EQ(after["fov_y_deg"], before["fov_y_deg"]);
  }
  // Fitted to the sphere, the far bunny stays inside near and far.
  const json sphere = camera_of(scene + " --fit 0");
  const Vec3 eye = vec3_of(sphere["eye"]);
  const Vec3 ahead = normalize_or_zero(vec3_of(sphere["target"]) - eye);
  const float bunny_depth = dot(Vec3{6, 1, -3} - eye, ahead);  // its centre; its radius is 1.4
  EXPECT_LT(sphere["near"].get<float>(), bunny_depth - 1.4f);
  EXPECT_GT(sphere["far"].get<float>(), bunny_depth + 1.4f);
  // All of them: both in one frame, wider than either alone.
  RunResult all = run_phong("render " + scene + " --fit all -q -o " + (dir / "all.png").string());
  ASSERT_EQ(all.exit_code, 0) << all.err;
  const Box both = covered_box(read_png(dir / "all.png").value());
  EXPECT_FALSE(both.touches_border);
  EXPECT_GE(both.width_share, 0.75);
}

TEST(CliFit, FitsAnOrthographicCameraBySpan) {
  const fs::path dir = fresh_dir("fit_ortho");
  const std::string scene =
      two_object_scene(dir, R"(, "projection": "orthographic", "ortho_height": 40)").string();
  RunResult r = run_phong("render " + scene + " --fit 1 -q -o " + (dir / "o.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Box box = covered_box(read_png(dir / "o.png").value());
  EXPECT_FALSE(box.touches_border);
  EXPECT_GE(std::max(box.width_share, box.height_share), 0.6);
  EXPECT_LE(std::max(box.width_share, box.height_share), 0.87);
  EXPECT_LT(camera_of(scene + " --fit 1")["ortho_height"].get<float>(), 20);
}

TEST(CliFit, AModelsFitIsItsFramingAndZoomStillApplies) {
  const json framed = camera_of(std::string(PHONG_BUNNY_OBJ) + " --size 200x150");
  const json fitted = camera_of(std::string(PHONG_BUNNY_OBJ) + " --size 200x150 --fit all");
  for (const char* key : {"eye", "target"})
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(fitted[key][i].get<float>(), framed[key][i].get<float>(), 1e-4) << key;
  const json zoomed = camera_of(std::string(PHONG_BUNNY_OBJ) + " --size 200x150 --fit 0 --zoom 2");
  const float d_framed = length(vec3_of(framed["eye"]) - vec3_of(framed["target"]));
  const float d_zoomed = length(vec3_of(zoomed["eye"]) - vec3_of(zoomed["target"]));
  EXPECT_NEAR(d_zoomed, d_framed / 2, 1e-3 * d_framed);
}

TEST(CliFit, TheSavedSceneHoldsTheFittedCameraAndDrawsTheSameImage) {
  const fs::path dir = fresh_dir("fit_saved");
  const std::string models = std::string(PHONG_BUNNY_OBJ) + " " + model("OBJ/box.obj") +
                             " --layout grid --view front --size 96x64";
  for (const std::string& ortho : {std::string(), std::string(" --ortho")}) {
    SCOPED_TRACE(ortho);
    RunResult direct =
        run_phong("render " + models + ortho + " --fit box.obj -q -o " +
                  (dir / "direct.png").string() + " --save-scene " + (dir / "fit.json").string());
    ASSERT_EQ(direct.exit_code, 0) << direct.err;
    RunResult again = run_phong("render " + (dir / "fit.json").string() + " -q -o " +
                                (dir / "again.png").string());
    ASSERT_EQ(again.exit_code, 0) << again.err;
    EXPECT_EQ(read_all((dir / "direct.png").string()), read_all((dir / "again.png").string()));
    const json saved = json::parse(read_all((dir / "fit.json").string()), nullptr, false);
    const json unfitted = camera_of(models + ortho);
    EXPECT_NE(saved["camera"]["target"], unfitted["target"]) << "the fit is saved";
  }
}

TEST(CliFit, AnObjectTheSceneDoesNotHaveExitsTwoNamingTheArgument) {
  const fs::path dir = fresh_dir("fit_bad");
  const std::string scene = two_object_scene(dir).string();
  RunResult index = run_phong("render " + scene + " --fit 2 -o " + (dir / "x.png").string());
  EXPECT_EQ(index.exit_code, 2);
  EXPECT_NE(index.err.find("--fit 2: the scene has 2 objects (indices 0 to 1)"), std::string::npos)
      << index.err;
  RunResult name = run_phong("validate " + scene + " --fit teapot.obj");
  EXPECT_EQ(name.exit_code, 2);
  EXPECT_NE(name.err.find("--fit teapot.obj: no object"), std::string::npos) << name.err;
  EXPECT_NE(name.err.find("its models: bunny.obj"), std::string::npos) << name.err;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

// An upload folder holding a scene, and a real model outside it.
struct ConfineFolders {
  fs::path dir, upload;
};

ConfineFolders confine_folders(const std::string& name) {
  ConfineFolders f{fresh_dir(name), {}};
  f.upload = f.dir / "upload";
  fs::create_directories(f.upload);
  fs::copy_file(model("OBJ/box.obj"), f.dir / "outside.obj");
  fs::copy_file(model("OBJ/box.obj"), f.upload / "box.obj");
  return f;
}

TEST(CliConfine, AScenesModelOutsideTheFolderIsRefusedWithItsPointer) {
  const ConfineFolders f = confine_folders("confine_scene");
  std::ofstream(f.upload / "scene.json")
      << R"({"objects": [{"mesh": "box.obj"}, {"mesh": "../outside.obj"}]})";
  const std::string out = (f.dir / "x.png").string();
  RunResult r = run_phong("render " + (f.upload / "scene.json").string() + " --confine " +
                          f.upload.string() + " -o " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("scene.json /objects/1/mesh: \""), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("resolves to \"" + fs::canonical(f.dir / "outside.obj").string() +
                       "\", outside the confined folder \"" + fs::canonical(f.upload).string() +
                       "\"; refused"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));

  // Without --confine the sibling folder's model is read, as a model's own paths are.
  RunResult free = run_phong("render " + (f.upload / "scene.json").string() + " -q -o " + out);
  EXPECT_EQ(free.exit_code, 0) << free.err;
}

TEST(CliConfine, ASceneInsideTheFolderRendersAndEveryWayOutIsRefused) {
  const ConfineFolders f = confine_folders("confine_ways");
  const fs::path scene = f.upload / "scene.json";
  std::ofstream(scene) << R"({"image": {"width": 32, "height": 24},
    "materials": {"m": {"diffuse": [1, 1, 1]}},
    "objects": [{"mesh": "box.obj", "material": "m"}]})";
  const std::string confine = " --confine " + f.upload.string() + " ";
  RunResult inside =
      run_phong("render " + scene.string() + confine + "-q -o " + (f.dir / "in.png").string());
  EXPECT_EQ(inside.exit_code, 0) << inside.err;

  // An edit that leads out, a texture image outside, a symlink inside that points out, an
  // absolute path, and the scene file itself outside the folder.
  fs::create_symlink(f.dir / "outside.obj", f.upload / "link.obj");
  std::ofstream(f.dir / "wood.png") << "not read";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--set '/objects/0/mesh=\"../outside.obj\"'", "/objects/0/mesh: "},
      {"--set '/materials/m/diffuse_map=\"../wood.png\"'", "/materials/m/diffuse_map: "},
      {"--set '/objects/0/mesh=\"link.obj\"'", "/objects/0/mesh: "},
      {"--set '/objects/0/mesh=\"" + (f.dir / "outside.obj").string() + "\"'", "/objects/0/mesh: "},
  };
  for (const auto& [edit, pointer] : cases) {
    SCOPED_TRACE(edit);
    RunResult r = run_phong("render " + scene.string() + confine + edit + " -o " +
                            (f.dir / "out.png").string());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("scene.json " + pointer), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("outside the confined folder"), std::string::npos) << r.err;
  }
  std::ofstream(f.dir / "outer.json") << R"({"objects": [{"primitive": "cube"}]})";
  RunResult outer = run_phong("validate " + (f.dir / "outer.json").string() + confine);
  EXPECT_EQ(outer.exit_code, 2);
  EXPECT_NE(outer.err.find("scene file \""), std::string::npos) << outer.err;
  EXPECT_FALSE(fs::exists(f.dir / "out.png"));
}

json validated(const std::string& args) {
  RunResult r = run_phong("validate " + args + " --json");
  EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
  return json::parse(r.out, nullptr, false);
}

TEST(CliSeveralModels, DrawsThemTogetherAtTheirOwnCoordinatesFramedTogether) {
  const std::string bunny = PHONG_BUNNY_OBJ, spider = model("STL/Spider_binary.stl");
  const json one = validated(bunny), other = validated(spider);
  const json both = validated(bunny + " " + spider + " --view front");
  ASSERT_EQ(both["objects"].size(), 2u);
  EXPECT_EQ(both["triangles"], one["triangles"].get<int>() + other["triangles"].get<int>());
  EXPECT_EQ(both["objects"][0]["bounds"], one["bounds"]) << "nothing is moved";
  EXPECT_EQ(both["objects"][1]["bounds"], other["bounds"]);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(
        both["bounds"]["min"][i].get<float>(),
        std::min(one["bounds"]["min"][i].get<float>(), other["bounds"]["min"][i].get<float>()));
    EXPECT_EQ(
        both["bounds"]["max"][i].get<float>(),
        std::max(one["bounds"]["max"][i].get<float>(), other["bounds"]["max"][i].get<float>()));
  }
  // Framed on the union: the camera aims at its centre.
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(
        both["camera"]["target"][i].get<float>(),
        0.5f * (both["bounds"]["min"][i].get<float>() + both["bounds"]["max"][i].get<float>()),
        1e-4);
  const fs::path dir = fresh_dir("several");
  // The spider is Z-up: --up turns both, and they are framed turned.
  RunResult r = run_phong("render " + bunny + " " + spider +
                          " --up +Z --size 200x150 --samples 1 -q -o " + (dir / "b.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image image = read_png(dir / "b.png").value();
  const Color background = image.at(0, 0);
  bool border_clear = true;
  int covered = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const bool drawn = !(image.at(x, y) == background);
      covered += drawn;
      if (drawn && (x == 0 || y == 0 || x == image.width - 1 || y == image.height - 1))
        border_clear = false;
    }
  EXPECT_TRUE(border_clear) << "both models inside the frame";
  EXPECT_GT(covered, image.width * image.height / 10);
  const json turned = validated(bunny + " " + spider + " --up +Z");
  EXPECT_NEAR(turned["bounds"]["max"][1].get<float>(), other["bounds"]["max"][2].get<float>(), 1e-4)
      << "the spider's +Z is up";
  // --fit names one of them by its file: the camera is aimed at that model alone.
  const json fitted = validated(bunny + " " + spider + " --fit bunny.obj");
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(
        fitted["camera"]["target"][i].get<float>(),
        0.5f * (one["bounds"]["min"][i].get<float>() + one["bounds"]["max"][i].get<float>()), 1e-4);
}

TEST(CliSeveralModels, EachKeepsItsMaterialsAndANameTwoGiveIsLeftOut) {
  const fs::path dir = fresh_dir("several_materials");
  const std::string cube = model("OBJ/cube_usemtl.obj"), bunny = PHONG_BUNNY_OBJ;
  auto saved = [&](const std::string& models, const std::string& name) {
    const fs::path file = dir / (name + ".json");
    RunResult r = run_phong("render " + models + " --save-scene " + file.string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json::parse(read_all(file.string()), nullptr, false);
  };
  // The cube's materials by name, the bunny (which has none) the default one.
  const json mixed = saved(cube + " " + bunny, "mixed");
  EXPECT_TRUE(mixed["materials"].contains("mtl")) << mixed["materials"];
  EXPECT_TRUE(mixed["materials"].contains("model")) << mixed["materials"];
  EXPECT_FALSE(mixed["objects"][0].contains("material"));
  EXPECT_EQ(mixed["objects"][1]["material"], "model");
  EXPECT_EQ(mixed["lights"].size(), 3u) << "the rig";
  // The same file twice: each of its names given twice, so none is listed (each copy keeps its
  // own), and the saved scene still renders.
  const json twice = saved(cube + " " + cube, "twice");
  EXPECT_FALSE(twice.contains("materials") && twice["materials"].contains("mtl")) << twice;
  RunResult r = run_phong("render " + (dir / "twice.json").string() + " --size 64x48 -q -o " +
                          (dir / "twice.png").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // The saved scene of several models draws what they draw.
  RunResult direct = run_phong("render " + cube + " " + bunny + " --size 64x48 -q -o " +
                               (dir / "direct.png").string());
  RunResult again = run_phong("render " + (dir / "mixed.json").string() + " --size 64x48 -q -o " +
                              (dir / "again.png").string());
  ASSERT_EQ(direct.exit_code, 0) << direct.err;
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(read_all((dir / "direct.png").string()), read_all((dir / "again.png").string()));
}

TEST(CliSeveralModels, AGridPlacesThemSideBySideStandingOnTheFloor) {
  const std::string models = std::string(PHONG_BUNNY_OBJ) + " " + model("STL/Spider_binary.stl") +
                             " " + model("OBJ/box.obj") + " --up +Z --layout grid";
  const json grid = validated(models);
  ASSERT_EQ(grid["objects"].size(), 3u);
  for (const json& o : grid["objects"])
    EXPECT_NEAR(o["bounds"]["min"][1].get<float>(), 0, 1e-5) << "standing on y = 0: " << o;
  // No two footprints (x and z extents) overlap.
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) {
      const json &p = grid["objects"][a]["bounds"], &q = grid["objects"][b]["bounds"];
      const bool apart_x = p["max"][0].get<float>() < q["min"][0].get<float>() ||
                           q["max"][0].get<float>() < p["min"][0].get<float>();
      const bool apart_z = p["max"][2].get<float>() < q["min"][2].get<float>() ||
                           q["max"][2].get<float>() < p["min"][2].get<float>();
      EXPECT_TRUE(apart_x || apart_z) << a << " and " << b;
    }
  // The saved scene carries the moves: it draws the same image.
  const fs::path dir = fresh_dir("grid");
  RunResult direct =
      run_phong("render " + models + " --size 96x64 -q -o " + (dir / "direct.png").string() +
                " --save-scene " + (dir / "grid.json").string());
  ASSERT_EQ(direct.exit_code, 0) << direct.err;
  RunResult again = run_phong("render " + (dir / "grid.json").string() + " --size 96x64 -q -o " +
                              (dir / "again.png").string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(read_all((dir / "direct.png").string()), read_all((dir / "again.png").string()));
  // One model has nothing to lay out: the grid leaves its scene as it was.
  EXPECT_EQ(validated(std::string(PHONG_BUNNY_OBJ) + " --layout grid")["camera"],
            validated(PHONG_BUNNY_OBJ)["camera"]);

  RunResult bad_layout = run_phong("validate " + std::string(PHONG_BUNNY_OBJ) + " " +
                                   PHONG_BUNNY_OBJ + " --layout row");
  EXPECT_EQ(bad_layout.exit_code, 2);
  EXPECT_NE(bad_layout.err.find("--layout: \"row\" is not one of as-is, grid"), std::string::npos)
      << bad_layout.err;
  RunResult file = run_phong("validate " + scene("plane_sixty_degrees.json") + " --layout grid");
  EXPECT_EQ(file.exit_code, 2);
  EXPECT_NE(file.err.find("--layout places several models"), std::string::npos) << file.err;
}

TEST(CliSeveralModels, ASceneFileOrACameraWithSeveralModelsExitsTwo) {
  const fs::path dir = fresh_dir("several_bad");
  const std::string out = " -o " + (dir / "x.png").string();
  RunResult file_first =
      run_phong("render " + scene("plane_sixty_degrees.json") + " " + PHONG_BUNNY_OBJ + out);
  EXPECT_EQ(file_first.exit_code, 2);
  EXPECT_NE(file_first.err.find("must then be a model"), std::string::npos) << file_first.err;
  RunResult json_after = run_phong(std::string("render ") + PHONG_BUNNY_OBJ + " " +
                                   scene("plane_sixty_degrees.json") + out);
  EXPECT_EQ(json_after.exit_code, 2);
  EXPECT_NE(json_after.err.find("plane_sixty_degrees.json: drawn with other models"),
            std::string::npos)
      << json_after.err;
  RunResult camera = run_phong(std::string("render ") + PHONG_BUNNY_OBJ + " " + PHONG_BUNNY_OBJ +
                               " --camera 0" + out);
  EXPECT_EQ(camera.exit_code, 2);
  EXPECT_NE(camera.err.find("--camera"), std::string::npos) << camera.err;
  RunResult missing = run_phong(std::string("render ") + PHONG_BUNNY_OBJ + " " +
                                (dir / "nothere.obj").string() + out);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nothere.obj"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

// Pixels of a and b (the same size) that differ, and how many of them lie in the lower-left
// corner's box of side `corner`.
struct Differences {
  int all = 0, in_corner = 0;
};
Differences differences(const Image& a, const Image& b, int corner) {
  Differences d;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (!(a.at(x, y) == b.at(x, y))) {
        ++d.all;
        d.in_corner += x < corner && y >= a.height - corner;
      }
  return d;
}

TEST(CliOverlay, DrawsTheWireframeAndTheAxesOverTheImageAndWritesNothingElse) {
  const fs::path dir = fresh_dir("overlay");
  const std::string box = model("OBJ/box.obj"), size = " --size 160x120 -q";
  ASSERT_EQ(run_phong("render " + box + size + " -o " + (dir / "plain.png").string()).exit_code, 0);
  for (const char* what : {"wireframe", "axes", "wireframe,axes"})
    ASSERT_EQ(run_phong("render " + box + size + " --overlay " + what + " -o " +
                        (dir / (std::string(what) + ".png")).string())
                  .exit_code,
              0)
        << what;
  const Image plain = read_png(dir / "plain.png").value();
  // The axes: in the lower-left corner only (8 + 16 + 16 + 8 pixels at this size, and a margin).
  const Differences axes = differences(plain, read_png(dir / "axes.png").value(), 50);
  EXPECT_GT(axes.in_corner, 20);
  EXPECT_EQ(axes.all, axes.in_corner);
  // The wireframe: the cube's edges, across the image.
  const Differences wires = differences(plain, read_png(dir / "wireframe.png").value(), 50);
  EXPECT_GT(wires.all, 200);
  EXPECT_GT(wires.all, 5 * wires.in_corner);
  const Differences both = differences(plain, read_png(dir / "wireframe,axes.png").value(), 50);
  EXPECT_GE(both.all, wires.all);
  // The depth image the wireframe needs is not a file the user asked for.
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names.size(), 4u);
  ASSERT_EQ(run_phong("render " + box + size + " --overlay wireframe --aov depth -o " +
                      (dir / "with_depth.png").string())
                .exit_code,
            0);
  EXPECT_TRUE(fs::exists(dir / "with_depth.depth.png"));
}

TEST(CliOverlay, RefusesWhatItCannotDrawOn) {
  const fs::path dir = fresh_dir("overlay_bad");
  const std::string out = " -o " + (dir / "x.png").string();
  auto unknown = run_phong("render -q --overlay grid" + out);
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.err, "phong: --overlay: \"grid\" is not one of wireframe, axes\n");
  auto exr = run_phong("render -q --overlay axes -o " + (dir / "x.exr").string());
  EXPECT_EQ(exr.exit_code, 2);
  EXPECT_NE(exr.err.find("--overlay draws on 8-bit images"), std::string::npos) << exr.err;
  EXPECT_EQ(run_phong("render -q --overlay axes --16bit" + out).exit_code, 2);
  EXPECT_EQ(run_phong("render -q --overlay axes --turntable 3 --frames " + (dir / "f").string())
                .exit_code,
            2);
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace phong::test
