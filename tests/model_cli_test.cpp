// Models straight from the command line, --set, sweeps with contact sheets, shards and
// turntables (issue 10), run as a user runs them.
#include <gtest/gtest.h>

#include "cli_support.hpp"
#include "phong/image/image.hpp"
#include "phong/sheet/contact_sheet.hpp"

#include <filesystem>
#include <fstream>
#include <set>

namespace phong::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path fresh_dir(const std::string& name) { return fresh_test_dir("model_cli", name); }

// Runs phong in dir; returns the exit code and what it printed on both streams.
std::pair<int, std::string> run_in(const fs::path& dir, const std::string& args) {
  std::string command =
      "cd '" + dir.string() + "' && " + PHONG_EXE + " " + args + " 2>&1 </dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  std::string said;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) said += buffer;
  int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, said};
}

// The model scene's background, [0.09, 0.095, 0.11], as the 8-bit PNG stores it.
bool is_background(const Color& c) {
  return to_unorm8(c.r) == to_unorm8(0.09f) && to_unorm8(c.g) == to_unorm8(0.095f) &&
         to_unorm8(c.b) == to_unorm8(0.11f);
}

struct Coverage {
  double share = 0;
  double extent = 0;  // of the covered pixels' box: the larger of its shares of width and height
  bool touches_border = false;
};

Coverage coverage_of(const Image& image) {
  Coverage c;
  int covered = 0, x0 = image.width, y0 = image.height, x1 = -1, y1 = -1;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (!is_background(image.at(x, y))) {
        ++covered;
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
  c.share = double(covered) / (double(image.width) * image.height);
  if (covered > 0)
    c.extent = std::max(double(x1 - x0 + 1) / image.width, double(y1 - y0 + 1) / image.height);
  c.touches_border =
      covered > 0 && (x0 == 0 || y0 == 0 || x1 == image.width - 1 || y1 == image.height - 1);
  return c;
}

void expect_model_in_frame(const std::string& model, const std::string& flags,
                           const fs::path& out) {
  RunResult r = run_phong("render -q " + model + " " + flags + " -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << model << "\n" << r.err;
  auto image = read_png(out);
  ASSERT_TRUE(image) << image.error().message;
  Coverage c = coverage_of(image.value());
  // Framed: the model's box spans much of the frame (a ring covers little of its own box).
  EXPECT_GT(c.extent, 0.5) << model << " " << flags;
  EXPECT_GT(c.share, 0.01) << model << " " << flags;
  EXPECT_LT(c.share, 0.95) << model << " " << flags;
  EXPECT_FALSE(c.touches_border) << model << " " << flags;
}

TEST(CliModel, RendersTheBunnyInsideTheFrameFromEveryView) {
  fs::path dir = fresh_dir("views");
  for (const char* view :
       {"three-quarter", "front", "back", "left", "right", "top", "bottom", "iso"})
    expect_model_in_frame(PHONG_BUNNY_OBJ, std::string("--size 200x150 --samples 1 --view ") + view,
                          dir / (std::string(view) + ".png"));
  expect_model_in_frame(PHONG_BUNNY_OBJ, "--size 120x300 --samples 1", dir / "tall.png");
}

// The covered pixels' bounding box, width over height.
double covered_aspect(const Image& image) {
  int x0 = image.width, y0 = image.height, x1 = -1, y1 = -1;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (!is_background(image.at(x, y)))
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  return x1 < x0 ? 0 : double(x1 - x0 + 1) / double(y1 - y0 + 1);
}

TEST(CliModel, UpTurnsAModelWhoseUpIsAnotherAxis) {
  // A post ten times taller along one axis than wide: seen front on, it stands only when that
  // axis is taken as up.
  fs::path dir = fresh_dir("up");
  for (const auto& [axis, up] : {std::pair{2, "+Z"}, std::pair{0, "-X"}, std::pair{1, "+Y"}}) {
    const fs::path post = dir / ("post_" + std::to_string(axis) + ".obj");
    {
      std::ofstream obj(post);
      for (int corner = 0; corner < 8; ++corner) {
        float p[3] = {0.1f * float(corner & 1), 0.1f * float(corner >> 1 & 1),
                      0.1f * float(corner >> 2 & 1)};
        p[axis] *= 10;
        obj << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
      }
      obj << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
    }
    const fs::path standing = dir / ("standing_" + std::to_string(axis) + ".png");
    RunResult r = run_phong("render -q " + post.string() +
                            " --two-sided --cull none --view front "
                            "--size 200x200 --samples 1 --up " +
                            up + " -o " + standing.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    auto image = read_png(standing);
    ASSERT_TRUE(image) << image.error().message;
    EXPECT_LT(covered_aspect(image.value()), 0.3) << up;  // tall and narrow
  }
  // Without --up a Z-up post lies on its side (seen from the left: along the image).
  const fs::path lying = dir / "lying.png";
  RunResult r = run_phong("render -q " + (dir / "post_2.obj").string() +
                          " --two-sided --cull none --view left --size 200x200 --samples 1 -o " +
                          lying.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto image = read_png(lying);
  ASSERT_TRUE(image);
  EXPECT_GT(covered_aspect(image.value()), 3.0);
  // What --up takes, and what it refuses.
  r = run_phong("render -q " + (dir / "post_2.obj").string() + " --up Z+ -o " + lying.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "phong: --up: \"Z+\" is not one of +X, -X, +Y, -Y, +Z, -Z\n");
  r = run_phong("render -q --up +Z -o " + lying.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--up turns a model"), std::string::npos) << r.err;
}

TEST(CliModel, RendersEveryTestModelThatLoadsInsideTheFrame) {
  fs::path dir = fresh_dir("assimp");
  int rendered = 0;
  std::set<std::string> formats;
  for (const char* folder : {"OBJ", "PLY", "STL"})
    for (const auto& entry : fs::directory_iterator(fs::path(PHONG_ASSIMP_MODELS) / folder)) {
      std::string ext = entry.path().extension().string();
      for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
      if (ext != ".obj" && ext != ".ply" && ext != ".stl") continue;
      std::string model = "'" + entry.path().string() + "'";
      if (run_phong("validate " + model).exit_code != 0) continue;
      expect_model_in_frame(model, "--size 160x120 --samples 1",
                            dir / (entry.path().filename().string() + ".png"));
      ++rendered;
      formats.insert(ext);
    }
  EXPECT_GE(rendered, 20);
  EXPECT_EQ(formats.size(), 3u);
}

TEST(CliModel, UsesTheModelsMtlMaterials) {
  // The example cube's MTL makes its sides brick red and its top glazed blue; the default
  // material would be grey.
  fs::path out = fresh_dir("mtl") / "cube.png";
  std::string model = PHONG_EXAMPLES_DIR "/two-materials.obj";
  RunResult r = run_phong("render -q " + model + " --size 160x120 -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto image = read_png(out);
  ASSERT_TRUE(image);
  int red = 0, blue = 0;
  for (const Color& c : image.value().pixels) {
    if (c.r > 2 * c.b && c.r > 0.15f) ++red;
    if (c.b > 2 * c.r && c.b > 0.3f) ++blue;
  }
  EXPECT_GT(red, 1000);
  EXPECT_GT(blue, 500);
  RunResult v = run_phong("validate " + model);
  // The model's own two, listed by name for --set; none made up by the scene.
  EXPECT_NE(v.out.find("materials: 2"), std::string::npos) << v.out;
}

// A textured quad: an OBJ whose MTL's map_Kd names `image` with a Windows separator.
void write_textured_quad(const fs::path& dir, const std::string& image) {
  std::ofstream(dir / "quad.obj") << "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                                     "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl pic\n"
                                     "f 1/1 2/2 3/3 4/4\n";
  std::ofstream(dir / "quad.mtl") << "newmtl pic\nKd 1 1 1\nmap_Kd -blendu on .\\" << image << "\n";
}

TEST(CliModel, DrawsAnObjsDiffuseMapAndWarnsOnceOfAnOptionItDoesNotApply) {
  const fs::path dir = fresh_dir("textured");
  Image red_left(2, 1);
  red_left.at(0, 0) = {1, 0, 0};
  red_left.at(1, 0) = {0, 0, 1};
  ASSERT_TRUE(write_png(dir / "pic.png", red_left));
  write_textured_quad(dir, "pic.png");
  auto [code, said] = run_in(dir, "render quad.obj --size 64x64 -o quad.png");
  ASSERT_EQ(code, 0) << said;
  EXPECT_NE(said.find("quad.mtl:3: map option -blendu is not applied"), std::string::npos) << said;
  auto image = read_png(dir / "quad.png");
  ASSERT_TRUE(image);
  const Color left = image.value().at(20, 32), right = image.value().at(44, 32);
  EXPECT_GT(left.r, 2 * left.b) << "the picture's red half is on the left";
  EXPECT_GT(right.b, 2 * right.r);
}

TEST(CliModel, BlendsAnObjsSeeThroughMaterialAndSetChangesItsAlpha) {
  // A red quad of dissolve 0.5 over a blue background: the scene made for the model keeps the
  // MTL's alpha in its material of that name, so the quad blends, and --set reaches it.
  const fs::path dir = fresh_dir("dissolve");
  std::ofstream(dir / "quad.obj") << "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                                     "usemtl glass\nf 1 2 3 4\n";
  std::ofstream(dir / "quad.mtl") << "newmtl glass\nKa 0 0 0\nKd 0 0 0\nKs 0 0 0\nKe 1 0 0\n"
                                     "d 0.5\n";
  const std::string flags = " --size 32x32 --samples 1 --background 0,0,1 -q";
  auto [code, said] = run_in(dir, "render quad.obj" + flags + " -o half.png");
  ASSERT_EQ(code, 0) << said;
  auto [opaque_code, opaque_said] =
      run_in(dir, "render quad.obj" + flags + " --set /materials/glass/alpha=1 -o whole.png");
  ASSERT_EQ(opaque_code, 0) << opaque_said;
  auto half = read_png(dir / "half.png"), whole = read_png(dir / "whole.png");
  ASSERT_TRUE(half && whole);
  const Color blended = half.value().at(16, 16), red = whole.value().at(16, 16);
  EXPECT_NEAR(blended.r, 0.5f, 1.0f / 255) << "half the quad's red";
  EXPECT_NEAR(blended.b, 0.5f, 1.0f / 255) << "half the background's blue";
  EXPECT_EQ(red, (Color{1, 0, 0}));
}

TEST(CliModel, AppliesAnObjsEmissiveMapAndExplainShowsItsTexel) {
  // A black quad that glows with its map_Ke picture, map_Ks taking its highlight away.
  const fs::path dir = fresh_dir("emissive_map");
  Image red_left(8, 1);  // wide halves: bilinear filtering blends only near the middle and ends
  for (int x = 0; x < 8; ++x) red_left.at(x, 0) = x < 4 ? Color{1, 0, 0} : Color{0, 0, 1};
  ASSERT_TRUE(write_png(dir / "pic.png", red_left));
  Image black(1, 1);
  ASSERT_TRUE(write_png(dir / "black.png", black));
  std::ofstream(dir / "quad.obj") << "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                                     "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl glow\n"
                                     "f 1/1 2/2 3/3 4/4\n";
  std::ofstream(dir / "quad.mtl")
      << "newmtl glow\nKa 0 0 0\nKd 0 0 0\nKs 1 1 1\nNs 10\nKe 1 1 1\nmap_Ke pic.png\n"
         "map_Ks black.png\n";
  auto [code, said] = run_in(dir, "render quad.obj --view front --size 64x64 -o quad.png");
  ASSERT_EQ(code, 0) << said;
  EXPECT_EQ(said.find("not applied"), std::string::npos) << said;
  auto image = read_png(dir / "quad.png");
  ASSERT_TRUE(image);
  const Color left = image.value().at(20, 32), right = image.value().at(44, 32);
  EXPECT_NEAR(left.r, 1, 1 / 255.0) << "the picture's red half glows on the left";
  EXPECT_NEAR(left.b, 0, 1 / 255.0);
  EXPECT_NEAR(right.b, 1, 1 / 255.0);
  auto [explain_code, text] = run_in(dir, "explain quad.obj 20 32 --view front --size 64x64");
  ASSERT_EQ(explain_code, 0) << text;
  EXPECT_NE(text.find("emissive map"), std::string::npos) << text;
  EXPECT_NE(text.find("the texel scales I_e before lighting"), std::string::npos) << text;
  EXPECT_NE(text.find("specular map"), std::string::npos) << text;
}

TEST(CliModel, ReadsAnObjsMapBumpAsANormalMapWithItsStrength) {
  // A quad facing the camera, lit from its right at a grazing angle: a normal map tilting its
  // normals to the right (+s) lights it more, the more with -bm 1 than -bm 0.2.
  const fs::path dir = fresh_dir("normal_map");
  Image tilted(1, 1);
  tilted.at(0, 0) = {0.8f, 0.5f, 0.8f};
  ASSERT_TRUE(write_png(dir / "tilted.png", tilted));
  std::ofstream(dir / "quad.obj") << "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                                     "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nusemtl m\n"
                                     "f 1/1/1 2/2/1 3/3/1 4/4/1\n";
  const std::string light = R"({"objects": [{"mesh": "quad.obj"}], "camera": {"eye": [0, 0, 3]},
      "lights": [{"type": "directional", "direction": [-1, 0, -0.2]}]})";
  std::ofstream(dir / "scene.json") << light;
  auto brightness = [&](const std::string& statement) {
    std::ofstream(dir / "quad.mtl") << "newmtl m\nKd 1 1 1\n" << statement << "\n";
    auto [code, text] = run_in(dir, "explain scene.json 32 32 --size 64x64 --json");
    EXPECT_EQ(code, 0) << text;
    const json j = json::parse(text);
    EXPECT_EQ(j.contains("normal_map"), !statement.empty()) << text;
    return j["pixel_color"][0].get<double>();
  };
  const double plain = brightness(""), weak = brightness("map_Bump -bm 0.2 tilted.png"),
               strong = brightness("map_Bump -bm 1 tilted.png");
  EXPECT_GT(weak, plain + 0.01);
  EXPECT_GT(strong, weak + 0.05);
  EXPECT_NEAR(brightness("norm tilted.png"), strong, 1e-6);
}

TEST(CliModel, AMissingOrBrokenTextureIsAWarningNamingTheMtlLineAndStrictMakesItAnError) {
  const fs::path dir = fresh_dir("missing_texture");
  write_textured_quad(dir, "nowhere.png");
  auto [code, said] = run_in(dir, "render quad.obj --size 32x32 -o quad.png");
  EXPECT_EQ(code, 0) << said;
  EXPECT_NE(said.find("quad.mtl:3: texture "), std::string::npos) << said;
  EXPECT_NE(said.find("nowhere.png"), std::string::npos) << said;
  EXPECT_NE(said.find("the material's own colour is used"), std::string::npos) << said;
  EXPECT_TRUE(fs::exists(dir / "quad.png"));

  std::ofstream(dir / "garbage.png") << "this is not a picture";
  write_textured_quad(dir, "garbage.png");
  auto [strict_code, strict_said] = run_in(dir, "render quad.obj --strict -o strict.png");
  EXPECT_EQ(strict_code, 2) << strict_said;
  EXPECT_NE(strict_said.find("garbage.png"), std::string::npos) << strict_said;
  EXPECT_NE(strict_said.find("--strict: 2 warnings"), std::string::npos)
      << strict_said;  // -blendu too
  EXPECT_FALSE(fs::exists(dir / "strict.png"));
}

TEST(CliModel, ValidateAndExplainTakeAModel) {
  RunResult v = run_phong(std::string("validate ") + PHONG_BUNNY_OBJ);
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_NE(v.out.find("(a model; the scene made for it, three-quarter view)"), std::string::npos)
      << v.out;
  EXPECT_NE(v.out.find("69666 triangles"), std::string::npos) << v.out;
  RunResult e =
      run_phong(std::string("explain ") + PHONG_BUNNY_OBJ + " 100 75 --size 200x150 --json");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_TRUE(json::parse(e.out)["covered"].get<bool>());  // the image centre is on the bunny
}

TEST(CliModel, ReadsAMaterialFromASiblingFolderAndConfineRefusesItNamingThePath) {
  const fs::path dir = fresh_dir("confine");
  fs::create_directories(dir / "upload");
  std::ofstream(dir / "red.mtl") << "newmtl red\nKd 1 0 0\n";
  std::ofstream(dir / "upload/m.obj")
      << "mtllib ..\\red.mtl\nv -1 -1 0\nv 1 -1 0\nv 0 1 0\nusemtl red\nf 1 2 3\n";
  auto [code, said] = run_in(dir, "render upload/m.obj --size 64x64 --view front -o red.png");
  ASSERT_EQ(code, 0) << said;
  auto image = read_png(dir / "red.png");
  ASSERT_TRUE(image);
  const Color centre = image.value().at(32, 36);
  EXPECT_GT(centre.r, 4 * centre.g) << "the sibling folder's red material is used";

  auto [refused, message] =
      run_in(dir, "render upload/m.obj --confine upload --size 64x64 -o refused.png");
  EXPECT_EQ(refused, 2) << message;
  EXPECT_NE(
      message.find("upload/m.obj:1:8: material library \"..\\red.mtl\" resolves to \"" +
                   (fs::canonical(dir) / "red.mtl").string() + "\", outside the confined folder"),
      std::string::npos)
      << message;
  EXPECT_FALSE(fs::exists(dir / "refused.png"));

  auto [outside, said_outside] =
      run_in(dir / "upload", "validate ../upload/m.obj --confine ../red.mtl");
  EXPECT_EQ(outside, 2) << said_outside;
  EXPECT_NE(said_outside.find("--confine"), std::string::npos) << said_outside;
  auto [scene, said_scene] = run_in(dir, std::string("render --confine upload -o x.png ") +
                                             PHONG_TEST_SCENES + "/plane_sixty_degrees.json");
  EXPECT_EQ(scene, 2) << said_scene;
  EXPECT_NE(said_scene.find("scene file \""), std::string::npos) << said_scene;
  EXPECT_NE(said_scene.find("outside the confined folder"), std::string::npos) << said_scene;
}

// The camera of the scene phong makes for the bunny with these flags, as --save-scene writes it.
json saved_camera(const fs::path& dir, const std::string& name, const std::string& flags) {
  const fs::path scene = dir / (name + ".json");
  RunResult r = run_phong(std::string("render ") + PHONG_BUNNY_OBJ + " " + flags +
                          " --save-scene " + scene.string());
  EXPECT_EQ(r.exit_code, 0) << flags << "\n" << r.err;
  return json::parse(read_all(scene.string()))["camera"];
}

Vec3 vec3_of(const json& j) { return {j[0].get<float>(), j[1].get<float>(), j[2].get<float>()}; }

TEST(CliModel, AzimuthElevationAndZoomMoveTheFramedCamera) {
  const fs::path dir = fresh_dir("orbit");
  const json right = saved_camera(dir, "right", "--view right");
  const json turned = saved_camera(dir, "turned", "--view front --azimuth 90");
  const Vec3 target = vec3_of(right["target"]);
  const float distance = length(vec3_of(right["eye"]) - target);
  EXPECT_LT(length(vec3_of(turned["eye"]) - vec3_of(right["eye"])), 1e-4f * distance)
      << "--view front --azimuth 90 is the right view";
  const json above = saved_camera(dir, "above", "--view front --elevation 90");
  const json top = saved_camera(dir, "top", "--view top");
  EXPECT_LT(length(vec3_of(above["eye"]) - vec3_of(top["eye"])), 1e-4f * distance);
  EXPECT_LT(length(vec3_of(above["up"]) - vec3_of(top["up"])), 1e-5f);
  const json zoomed = saved_camera(dir, "zoomed", "--view right --zoom 2");
  EXPECT_NEAR(length(vec3_of(zoomed["eye"]) - target), distance / 2, 1e-5f * distance);

  // Rendered: zoomed in, the bunny covers more of the image than framed.
  RunResult framed = run_phong(std::string("render -q ") + PHONG_BUNNY_OBJ +
                               " --size 96x72 --samples 1 -o " + (dir / "framed.png").string());
  RunResult closer =
      run_phong(std::string("render -q ") + PHONG_BUNNY_OBJ +
                " --size 96x72 --samples 1 --zoom 1.5 -o " + (dir / "closer.png").string());
  ASSERT_EQ(framed.exit_code, 0) << framed.err;
  ASSERT_EQ(closer.exit_code, 0) << closer.err;
  auto a = read_png(dir / "framed.png"), b = read_png(dir / "closer.png");
  ASSERT_TRUE(a && b);
  EXPECT_GT(coverage_of(b.value()).share, 1.8 * coverage_of(a.value()).share);
}

TEST(CliModel, ValidateAndRenderPrintJsonForBatchJobs) {
  RunResult v = run_phong(std::string("validate --json --view front ") + PHONG_BUNNY_OBJ);
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const json summary = json::parse(v.out);
  EXPECT_EQ(summary["triangles"], 69666);
  ASSERT_EQ(summary["objects"].size(), 1u);
  EXPECT_EQ(summary["objects"][0]["triangles"], 69666);
  EXPECT_EQ(summary["lights"]["directional"], 3);
  EXPECT_LT(summary["bounds"]["min"][1].get<double>(), summary["bounds"]["max"][1].get<double>());
  // The front view's eye is straight in front of the target.
  EXPECT_EQ(summary["camera"]["eye"][0], summary["camera"]["target"][0]);
  EXPECT_TRUE(summary["warnings"].is_array());

  const fs::path dir = fresh_dir("json");
  const fs::path out = dir / "bunny.png";
  RunResult r = run_phong(std::string("render -q --json --size 96x72 --aov depth -o ") +
                          out.string() + " " + PHONG_BUNNY_OBJ);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json report = json::parse(r.out);
  EXPECT_EQ(report["written"], json::array({out.string(), (dir / "bunny.depth.png").string()}));
  EXPECT_EQ(report["image"]["width"], 96);
  EXPECT_GT(report["triangles_drawn"].get<int>(), 1000);
  EXPECT_LE(report["triangles_drawn"].get<int>(), 69666);
  EXPECT_EQ(report["bands"], 1);  // 70k triangles' setups fit one band
  EXPECT_GT(report["seconds"]["total"].get<double>(), 0);
  EXPECT_LE(report["seconds"]["raster"].get<double>(), report["seconds"]["total"].get<double>());
  EXPECT_EQ(
      report["camera"],
      json::parse(
          run_phong(std::string("validate --json --size 96x72 ") + PHONG_BUNNY_OBJ).out)["camera"])
      << "the camera validate reports is the one rendered";

  RunResult both = run_phong("render --json -o -");
  EXPECT_EQ(both.exit_code, 2) << both.err;
  EXPECT_NE(both.err.find("--json prints on standard output"), std::string::npos) << both.err;
}

TEST(CliModel, AnOrbitFramesAGltfModelInsteadOfLookingThroughItsCamera) {
  const fs::path dir = fresh_dir("orbit_gltf");
  const std::string file = PHONG_ASSIMP_MODELS "/glTF2/cameras/Cameras.gltf";
  RunResult r =
      run_phong("render " + file + " --azimuth 20 --save-scene " + (dir / "orbit.json").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Not the file's first camera (its eye is at (0.5, 0.5, 3)): the framed one, turned.
  EXPECT_NE(json::parse(read_all((dir / "orbit.json").string()))["camera"]["eye"],
            json::array({0.5, 0.5, 3}));
  RunResult both = run_phong("render " + file + " -o x.png --camera 0 --zoom 2");
  EXPECT_EQ(both.exit_code, 2) << both.err;
  EXPECT_NE(both.err.find("--azimuth, --elevation, --zoom and --ortho change the framed camera"),
            std::string::npos)
      << both.err;
}

TEST(CliModel, SavedSceneRendersTheSameImage) {
  fs::path dir = fresh_dir("save");
  fs::path scene = dir / "sub" / "bunny.json";
  fs::create_directories(scene.parent_path());
  RunResult a = run_phong(std::string("render -q ") + PHONG_BUNNY_OBJ +
                          " --size 160x120 --view left --save-scene " + scene.string() + " -o " +
                          (dir / "direct.png").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  json saved = json::parse(read_all(scene.string()));
  EXPECT_EQ(saved["image"]["width"], 160);
  // The mesh path is relative to the saved file, so the pair can move together.
  EXPECT_FALSE(fs::path(saved["objects"][0]["mesh"].get<std::string>()).is_absolute());
  RunResult b = run_phong("render -q " + scene.string() + " -o " + (dir / "saved.png").string());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(read_all((dir / "direct.png").string()), read_all((dir / "saved.png").string()));
}

TEST(CliModel, SavedOrthographicSceneRendersTheSameImage) {
  fs::path dir = fresh_dir("save_ortho");
  fs::path scene = dir / "bunny.json";
  RunResult a = run_phong(std::string("render -q ") + PHONG_BUNNY_OBJ +
                          " --size 160x120 --set '/camera/projection=\"orthographic\"' "
                          "--set /camera/ortho_height=0.25 --save-scene " +
                          scene.string() + " -o " + (dir / "direct.png").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  json saved = json::parse(read_all(scene.string()));
  EXPECT_EQ(saved["camera"]["projection"], "orthographic");
  EXPECT_EQ(saved["camera"]["ortho_height"], 0.25);
  RunResult b = run_phong("render -q " + scene.string() + " -o " + (dir / "saved.png").string());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(read_all((dir / "direct.png").string()), read_all((dir / "saved.png").string()));
  // Not the perspective picture: the projection was applied.
  RunResult c = run_phong(std::string("render -q ") + PHONG_BUNNY_OBJ + " --size 160x120 -o " +
                          (dir / "perspective.png").string());
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(read_all((dir / "direct.png").string()), read_all((dir / "perspective.png").string()));
}

TEST(CliModel, SavesASceneInTheWorkingFolderWithARelativeMeshPath) {
  fs::path dir = fresh_dir("save_here");
  fs::copy_file(PHONG_EXAMPLES_DIR "/two-materials.obj", dir / "cube.obj");
  fs::copy_file(PHONG_EXAMPLES_DIR "/two-materials.mtl", dir / "two-materials.mtl");
  auto [code, said] = run_in(dir, "render cube.obj --save-scene cube.json");
  ASSERT_EQ(code, 0) << said;
  EXPECT_EQ(json::parse(read_all((dir / "cube.json").string()))["objects"][0]["mesh"], "cube.obj");
  fs::create_directories(dir / "elsewhere");
  auto [code2, said2] = run_in(dir / "elsewhere", "render -q ../cube.json --size 64x48 -o x.png");
  EXPECT_EQ(code2, 0) << said2;
}

TEST(CliModel, SavesTheBuiltInSceneAsAStartingPointThatRendersTheSameImage) {
  fs::path dir = fresh_dir("save_builtin");
  const std::string flags = " --size 96x54 --set /image/samples=1";
  auto [code, said] = run_in(dir, "render -q" + flags + " --save-scene start.json -o direct.png");
  ASSERT_EQ(code, 0) << said;
  EXPECT_EQ(json::parse(read_all((dir / "start.json").string()))["image"]["samples"], 1);
  auto [code2, said2] = run_in(dir, "render -q start.json --size 96x54 -o saved.png");
  ASSERT_EQ(code2, 0) << said2;
  EXPECT_EQ(read_all((dir / "direct.png").string()), read_all((dir / "saved.png").string()));
  // A scene file is not saved again: it is the user's file already.
  auto [code3, said3] = run_in(dir, "render start.json --save-scene again.json");
  EXPECT_EQ(code3, 2) << said3;
  EXPECT_NE(said3.find("SCENE is a scene file (copy it instead)"), std::string::npos) << said3;
  EXPECT_FALSE(fs::exists(dir / "again.json"));
}

TEST(CliSet, ChangesValuesAsTheIssueWritesThem) {
  fs::path dir = fresh_dir("set");
  fs::path scene = dir / "s.json";
  RunResult r = run_phong(
      std::string("render ") + PHONG_BUNNY_OBJ +
      " --set /materials/model/shininess=64 --set /lights/0/diffuse=[1,0,0] --save-scene " +
      scene.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json saved = json::parse(read_all(scene.string()));
  EXPECT_EQ(saved["materials"]["model"]["shininess"], 64);
  EXPECT_EQ(saved["lights"][0]["diffuse"], json::parse("[1,0,0]"));
}

TEST(CliSet, ReachesShadeAndExplain) {
  std::string scene = PHONG_TEST_SCENES "/plane_sixty_degrees.json";
  RunResult s = run_phong("shade " + scene + " --set /lights/0/diffuse=[0,0.5,0] --json");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  json d = json::parse(s.out)["lights"][0]["diffuse"];
  EXPECT_EQ(d[0], 0.0);
  EXPECT_NEAR(d[1].get<double>(), 0.25, 1e-6);  // Lambert at 60 degrees from the light: half of 0.5
  RunResult e =
      run_phong("explain " + scene + " 80 45 --size 160x90 --set /image/background=[1,0,0] --json");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  RunResult v = run_phong("validate " + scene + " --set /image/width=33");
  EXPECT_NE(v.out.find("image: 33x"), std::string::npos) << v.out;
}

struct BadCase {
  std::string args, message;
};

TEST(CliBadInput, ExitsTwoNamingTheArgument) {
  std::string scene = PHONG_TEST_SCENES "/plane_sixty_degrees.json";
  std::string dir = fresh_dir("bad").string();
  std::string empty_obj = dir + "/empty.obj";
  std::ofstream(empty_obj) << "v 0 0 0\nv 1 0 0\n";
  const BadCase cases[] = {
      {"render " + scene + " -o x.png --set /lights/4/diffuse=[1,0,0]",
       "--set /lights/4/diffuse=[1,0,0]: /lights/4 names nothing"},
      {"render " + scene + " -o x.png --set /camera/fovy=30",
       "--set /camera/fovy=30: " + scene + " /camera/fovy: unknown key"},
      {"render " + scene + " -o x.png --set /camera/fov_y_deg=wide",
       "--set /camera/fov_y_deg=wide: the value \"wide\" is not JSON"},
      {"render " + scene + " -o x.png --set '/camera/fov_y_deg=\"wide\"'",
       "--set /camera/fov_y_deg=\"wide\": " + scene + " /camera/fov_y_deg: expected a number"},
      {"shade " + scene + " --set /materials/white/shininess=-2",
       "--set /materials/white/shininess=-2: " + scene +
           " /materials/white/shininess: -2 is outside"},
      {"sweep " + scene + " -o x.png --vary /camera/fov_y_deg=ten:40:3",
       "--vary /camera/fov_y_deg=ten:40:3: FROM \"ten\" is not a number"},
      {"sweep " + scene + " -o x.png --vary /camera/fov_y_deg=10:40:0",
       "--vary /camera/fov_y_deg=10:40:0: COUNT \"0\""},
      {"sweep " + scene + " -o x.png --vary /camera/fov_y_deg=10:40:2.5",
       "--vary /camera/fov_y_deg=10:40:2.5: COUNT \"2.5\""},
      {"sweep " + scene + " -o x.png --vary /image/samples=1:16:3",
       "--vary /image/samples=1:16:3: " + scene + " /image/samples: 8.5 is not an integer"},
      {"sweep " + scene + " -o x.png --vary /camera/fov_y_deg=10:40",
       "--vary /camera/fov_y_deg=10:40: expected POINTER=FROM:TO:COUNT"},
      {"sweep " + scene +
           " -o x.png --vary /camera/fov_y_deg=10:40:50 --vary /materials/white/shininess=1:9:50",
       "--vary /materials/white/shininess=1:9:50: the sweep would have more than 1000 frames"},
      {"sweep " + scene + " --frames " + dir + " --vary /camera/fov_y_deg=10:40:3 --shard 3/3",
       "--shard 3/3: I must be less than N"},
      {"sweep " + scene + " --frames " + dir + " --vary /camera/fov_y_deg=10:40:3 --shard 1/0",
       "--shard: \"1/0\" is not I/N"},
      {"render " + scene + " --turntable 4 --frames " + dir + " --shard 5/2",
       "--shard 5/2: I must be less than N"},
      {"render " + scene + " -o x.png --azimuth 10",
       "--azimuth changes a model's camera (.obj, .ply, .stl, .gltf, .glb); a scene file keeps its "
       "own camera"},
      {"render " + empty_obj + " -o x.png --zoom 0", "--zoom: 0 is not in [0.01, 100]"},
      {"render " + empty_obj + " -o x.png --elevation nan", "--elevation: nan is not a finite"},
      {"render car.fbx -o x.png",
       "car.fbx: phong reads scene files (.json) and models (.obj, .ply, .stl, .gltf, .glb)"},
      {"render " + empty_obj + " -o x.png", "empty.obj"},
  };
  for (const BadCase& c : cases) {
    RunResult r = run_phong(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  }
}

TEST(CliBadInput, AnEmptyModelIsNotABlackImage) {
  fs::path dir = fresh_dir("empty");
  fs::path obj = dir / "lines.obj";
  std::ofstream(obj) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n";
  RunResult r = run_phong("render " + obj.string() + " -o " + (dir / "x.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("lines.obj"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

TEST(CliBadInput, AGigabyteModelThatCannotBeWhatItsHeaderSaysIsRefusedNamingTheFile) {
  fs::path dir = fresh_dir("garbage");
  fs::path stl = dir / "garbage.stl";
  std::ofstream(stl, std::ios::binary) << std::string(80, 'x') << std::string("\x07\0\0\0", 4);
  fs::resize_file(stl, std::uintmax_t(1) << 30);  // sparse: no disk for the zeros
  RunResult r = run_phong("render " + stl.string() + " -o " + (dir / "x.png").string());
  fs::remove(stl);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(stl.string() + ": binary STL of 1073741824 bytes, but its header declares "
                                      "7 triangles (434 bytes): truncated or corrupt"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "x.png"));
}

// A small sweep of the test plane: 2 x 3 frames of 96x64 (no shrinking on the sheet).
const std::string kSweep =
    " --size 96x64 --samples 1 --vary /materials/white/diffuse=[1,0,0]:[0,0,1]:2"
    " --vary /lights/0/direction=[-1,-1,0]:[1,-1,0]:3";

TEST(CliSweep, WritesOneLabelledCellPerCombination) {
  fs::path dir = fresh_dir("sweep");
  std::string scene = PHONG_TEST_SCENES "/plane_sixty_degrees.json";
  RunResult r = run_phong("sweep -q " + scene + kSweep + " -o " + (dir / "sheet.png").string() +
                          " --frames " + (dir / "frames").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json manifest = json::parse(read_all((dir / "frames" / "sweep.json").string()));
  ASSERT_EQ(manifest["frames"].size(), 6u);
  EXPECT_EQ(manifest["frames"][4]["values"]["/materials/white/diffuse"], json::parse("[0,0,1]"));
  EXPECT_EQ(manifest["frames"][4]["values"]["/lights/0/direction"], json::parse("[0,-1,0]"));

  auto sheet = read_png(dir / "sheet.png");
  ASSERT_TRUE(sheet) << sheet.error().message;
  SheetLayout layout = layout_sheet(6, 96, 64, 2, 3, SheetOptions{}.cell_width);
  ASSERT_EQ(sheet.value().width, layout.width);
  ASSERT_EQ(sheet.value().height, layout.height);
  EXPECT_EQ(layout.rows, 2);
  Color sheet_background = SheetOptions{}.background;
  for (int k = 0; k < 6; ++k) {
    auto frame = read_png(dir / "frames" / manifest["frames"][k]["file"].get<std::string>());
    ASSERT_TRUE(frame);
    // The cell is the frame, pixel for pixel.
    for (int y = 0; y < 64; y += 7)
      for (int x = 0; x < 96; x += 5)
        ASSERT_EQ(sheet.value().at(layout.cell_x(k) + x, layout.cell_y(k) + y).r,
                  frame.value().at(x, y).r);
    // Each of the two label lines under it has ink.
    for (int line = 0; line < 2; ++line) {
      int ink = 0;
      int top = layout.cell_y(k) + layout.cell_height + layout.gap / 2 + line * layout.line_height;
      for (int y = top; y < top + layout.line_height; ++y)
        for (int x = layout.cell_x(k); x < layout.cell_x(k) + layout.cell_width; ++x)
          if (to_unorm8(sheet.value().at(x, y).r) != to_unorm8(sheet_background.r)) ++ink;
      EXPECT_GT(ink, 30) << "cell " << k << " line " << line;
    }
  }
  // Different values make different images.
  EXPECT_NE(read_all((dir / "frames" / "frame_0000.png").string()),
            read_all((dir / "frames" / "frame_0005.png").string()));
}

TEST(CliSweep, AFontThatDoesNotLoadIsBadInput) {
  fs::path dir = fresh_dir("sweep_font");
  std::string scene = PHONG_TEST_SCENES "/plane_sixty_degrees.json";
  const std::string font = (dir / "no_such_font.ttf").string();
  RunResult r = run_phong("sweep -q " + scene + kSweep + " -o " + (dir / "sheet.png").string() +
                          " --font " + font);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("phong: " + font + ": ", 0), 0u) << r.err;
  EXPECT_FALSE(fs::exists(dir / "sheet.png"));
}

TEST(CliSweep, TheShardsTogetherAreTheWholeSweepBitForBit) {
  fs::path dir = fresh_dir("shards");
  std::string scene = PHONG_TEST_SCENES "/plane_sixty_degrees.json";
  RunResult whole = run_phong("sweep -q " + scene + kSweep + " -o " + (dir / "whole.png").string() +
                              " --frames " + (dir / "whole").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  for (int i = 0; i < 4; ++i) {
    RunResult part = run_phong("sweep -q " + scene + kSweep + " --frames " +
                               (dir / "parts").string() + " --shard " + std::to_string(i) + "/4");
    ASSERT_EQ(part.exit_code, 0) << part.err;
  }
  std::set<std::string> whole_files, part_files;
  for (const auto& e : fs::directory_iterator(dir / "whole"))
    whole_files.insert(e.path().filename().string());
  for (const auto& e : fs::directory_iterator(dir / "parts"))
    part_files.insert(e.path().filename().string());
  EXPECT_EQ(whole_files, part_files);
  EXPECT_EQ(whole_files.size(), 7u);  // six frames and sweep.json
  for (const std::string& f : whole_files)
    EXPECT_EQ(read_all((dir / "whole" / f).string()), read_all((dir / "parts" / f).string())) << f;
  RunResult sheet = run_phong("sweep -q " + scene + kSweep + " --assemble --frames " +
                              (dir / "parts").string() + " -o " + (dir / "assembled.png").string());
  ASSERT_EQ(sheet.exit_code, 0) << sheet.err;
  EXPECT_EQ(read_all((dir / "whole.png").string()), read_all((dir / "assembled.png").string()));
}

TEST(CliSweep, SrgbFramesAssembleIntoTheSheetTheSweepMakes) {
  // The frames hold sRGB levels; read back, each stands for the light it encodes, and the sheet
  // encodes that light to the same levels again.
  fs::path dir = fresh_dir("sweep_srgb");
  std::string scene = PHONG_TEST_SCENES "/plane_sixty_degrees.json";
  RunResult whole =
      run_phong("sweep -q " + scene + kSweep + " --encoding srgb -o " +
                (dir / "whole.png").string() + " --frames " + (dir / "frames").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const std::string frame = read_all((dir / "frames" / "frame_0000.png").string());
  EXPECT_NE(frame.substr(0, 64).find("sRGB"), std::string::npos);
  EXPECT_NE(read_all((dir / "whole.png").string()).substr(0, 64).find("sRGB"), std::string::npos);
  const std::string listed = read_all((dir / "frames" / "sweep.json").string());
  EXPECT_NE(listed.find("\"encoding\": \"srgb\""), std::string::npos) << listed;
  // Assembled without --encoding: the frames' sweep.json says how they were written.
  RunResult sheet =
      run_phong("sweep -q " + scene + kSweep + " --assemble --frames " + (dir / "frames").string() +
                " -o " + (dir / "assembled.png").string());
  ASSERT_EQ(sheet.exit_code, 0) << sheet.err;
  EXPECT_EQ(read_all((dir / "whole.png").string()), read_all((dir / "assembled.png").string()));
  RunResult linear =
      run_phong("sweep -q " + scene + kSweep + " -o " + (dir / "linear.png").string());
  ASSERT_EQ(linear.exit_code, 0) << linear.err;
  EXPECT_NE(read_all((dir / "linear.png").string()), read_all((dir / "whole.png").string()));
}

TEST(CliSweep, RefusesASheetItCouldNotWriteBeforeRendering) {
  fs::path dir = fresh_dir("sweep_unwritable");
  std::string scene = PHONG_TEST_SCENES "/plane_sixty_degrees.json";
  const fs::path missing = dir / "no_such_folder";
  RunResult r = run_phong("sweep -q " + scene + kSweep + " -o " + (missing / "sheet.png").string() +
                          " --frames " + (dir / "frames").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "phong: -o: cannot write \"" + (missing / "sheet.png").string() +
                       "\": " + missing.string() + ": No such file or directory\n");
  EXPECT_FALSE(fs::exists(dir / "frames")) << "frames rendered for a sheet it could not write";
}

TEST(CliSweep, AssemblingWithOtherVaryValuesThanTheFramesIsRefused) {
  fs::path dir = fresh_dir("assemble_other");
  std::string scene = PHONG_TEST_SCENES "/plane_sixty_degrees.json";
  RunResult r = run_phong("sweep -q " + scene + kSweep + " --frames " + (dir / "frames").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The same counts, other values: the frames would fit and the labels would lie.
  const std::string other =
      " --size 96x64 --samples 1 --vary /materials/white/diffuse=[0,1,0]:[0,0,1]:2"
      " --vary /lights/0/direction=[-1,-1,0]:[1,-1,0]:3";
  const fs::path sheet = dir / "sheet.png";
  r = run_phong("sweep -q " + scene + other + " --assemble --frames " + (dir / "frames").string() +
                " -o " + sheet.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("were rendered with other --vary values"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(sheet));
  // A folder with no sweep.json.
  fs::remove(dir / "frames" / "sweep.json");
  r = run_phong("sweep -q " + scene + kSweep + " --assemble --frames " + (dir / "frames").string() +
                " -o " + sheet.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("sweep.json: not a sweep's list of frames"), std::string::npos) << r.err;
}

TEST(CliTurntable, OrbitsFromTheScenesOwnView) {
  fs::path dir = fresh_dir("turntable");
  std::string model = PHONG_BUNNY_OBJ;
  RunResult still = run_phong("render -q " + model + " --size 96x72 --samples 1 -o " +
                              (dir / "still.png").string());
  ASSERT_EQ(still.exit_code, 0) << still.err;
  for (const char* shard : {"0/2", "1/2"}) {
    RunResult r =
        run_phong("render -q " + model + " --size 96x72 --samples 1 --turntable 4 --frames " +
                  (dir / "frames").string() + " --shard " + shard);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  std::set<std::string> frames;
  for (int k = 0; k < 4; ++k) {
    fs::path f = dir / "frames" / ("frame_000" + std::to_string(k) + ".png");
    ASSERT_TRUE(fs::exists(f)) << f;
    frames.insert(read_all(f.string()));
  }
  EXPECT_EQ(frames.size(), 4u);  // four different views
  EXPECT_EQ(read_all((dir / "frames" / "frame_0000.png").string()),
            read_all((dir / "still.png").string()));
}

// Every example runs as shipped, from a working directory that is not its own.
TEST(CliExamples, EveryExampleRendersFromAnyFolder) {
  fs::path dir = fresh_dir("examples");
  int examples = 0;
  for (const auto& e : fs::directory_iterator(PHONG_EXAMPLES_DIR)) {
    if (e.is_directory()) continue;  // examples/python/ has its own tests
    std::string ext = e.path().extension().string();
    if (ext == ".mtl") continue;  // the materials of an example .obj, not a file to run
    ASSERT_TRUE(ext == ".json" || ext == ".obj" || ext == ".ply" || ext == ".stl" || ext == ".gltf")
        << e.path() << ": what runs it?";
    fs::path out = dir / (e.path().filename().string() + ".png");
    auto [code, said] = run_in(dir, "render -q " + e.path().string() +
                                        " --size 160x90 --samples 1 -o " + out.filename().string());
    EXPECT_EQ(code, 0) << e.path() << "\n" << said;
    EXPECT_TRUE(said.empty()) << e.path() << " warns:\n" << said;
    EXPECT_TRUE(fs::exists(out)) << out;
    ++examples;
  }
  EXPECT_GE(examples, 3);
}

}  // namespace
}  // namespace phong::test
