// The paths inside model files (model_paths.hpp), through the OBJ and MTL loaders that use them.
#include "phong/mesh/model_paths.hpp"

#include "phong/mesh/load.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace phong {
namespace {

namespace fs = std::filesystem;

// A fresh folder for one test: models/, materials/, textures/ and outside/ are made in it.
fs::path fresh_folder(const std::string& test) {
  const fs::path root = fs::path(::testing::TempDir()) / ("model_paths_" + test);
  fs::remove_all(root);
  for (const char* sub : {"upload/models", "upload/materials", "upload/textures", "outside"})
    fs::create_directories(root / sub);
  return root;
}

void write(const fs::path& path, const std::string& content) {
  std::ofstream(path, std::ios::binary) << content;
}

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n";
const std::string kRedMaterial = "newmtl red\nKd 1 0 0\n";

MeshLimits confined_to(const fs::path& folder) {
  MeshLimits limits;
  limits.paths.confine = folder;
  return limits;
}

TEST(ModelPaths, ReadsAMaterialLibraryAndATextureFromSiblingFolders) {
  // Blender and three.js read "../materials/x.mtl": a model kept beside its textures' folder.
  const fs::path root = fresh_folder("sibling");
  write(root / "upload/materials/m.mtl", kRedMaterial + "map_Kd ../textures/wood.png\n");
  write(root / "upload/models/m.obj", "mtllib ../materials/m.mtl\n" + kTriangle);
  auto r = load_mesh(root / "upload/models/m.obj");
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r.value().mesh.materials.size(), 1u);
  const MeshMaterial& m = r.value().mesh.materials[0];
  EXPECT_EQ(m.material.diffuse, (Color{1, 0, 0}));
  ASSERT_TRUE(m.maps.diffuse);
  EXPECT_EQ(m.maps.diffuse->image, root / "upload/textures/wood.png");
}

TEST(ModelPaths, ReadsWindowsSeparatorsAsFolderSeparators) {
  const fs::path root = fresh_folder("backslashes");
  write(root / "upload/materials/m.mtl", kRedMaterial + "map_Kd ..\\textures\\wood.png\n");
  write(root / "upload/models/m.obj", "mtllib ..\\materials\\m.mtl\n" + kTriangle);
  auto r = load_mesh(root / "upload/models/m.obj", confined_to(root / "upload"));
  ASSERT_TRUE(r) << r.error().message;
  const MeshMaterial& m = r.value().mesh.materials.at(0);
  EXPECT_EQ(m.material.diffuse, (Color{1, 0, 0}));
  ASSERT_TRUE(m.maps.diffuse);
  EXPECT_EQ(m.maps.diffuse->image, fs::canonical(root) / "upload/textures/wood.png");
}

TEST(ModelPaths, ReadsADotBackslashMaterialLibraryBesideTheModel) {
  const fs::path root = fresh_folder("dot_backslash");
  write(root / "upload/models/m.mtl", kRedMaterial);
  write(root / "upload/models/m.obj", "mtllib .\\m.mtl\n" + kTriangle);
  auto r = load_mesh(root / "upload/models/m.obj");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r.value().mesh.materials.at(0).material.diffuse, (Color{1, 0, 0}));
  EXPECT_TRUE(r.value().warnings.empty());
}

TEST(ModelPaths, RefusesAMaterialLibraryOutsideTheConfinedFolderNamingIt) {
  const fs::path root = fresh_folder("escape");
  write(root / "outside/secret.mtl", kRedMaterial);
  write(root / "upload/models/m.obj", "mtllib ../../outside/secret.mtl\n" + kTriangle);
  auto r = load_mesh(root / "upload/models/m.obj", confined_to(root / "upload"));
  ASSERT_FALSE(r);
  const std::string expected =
      (root / "upload/models/m.obj").string() +
      ":1:8: material library \"../../outside/secret.mtl\" resolves to \"" +
      (fs::canonical(root) / "outside/secret.mtl").string() + "\", outside the confined folder \"" +
      fs::canonical(root / "upload").string() + "\"; refused";
  EXPECT_EQ(r.error().message, expected);
  // Without the confinement the same model reads the file, as it exists.
  auto unconfined = load_mesh(root / "upload/models/m.obj");
  ASSERT_TRUE(unconfined) << unconfined.error().message;
  EXPECT_EQ(unconfined.value().mesh.materials.at(0).material.diffuse, (Color{1, 0, 0}));
}

TEST(ModelPaths, RefusesAnAbsolutePathOutsideTheConfinedFolder) {
  const fs::path root = fresh_folder("absolute");
  write(root / "upload/models/m.obj", "mtllib /etc/passwd\n" + kTriangle);
  auto r = load_mesh(root / "upload/models/m.obj", confined_to(root / "upload"));
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find(":1:8: material library \"/etc/passwd\" resolves to"),
            std::string::npos)
      << r.error().message;
}

TEST(ModelPaths, RefusesASymlinkThatLeadsOutOfTheConfinedFolder) {
  const fs::path root = fresh_folder("symlink");
  write(root / "outside/secret.png", "not read");
  write(root / "outside/secret.mtl", kRedMaterial);
  fs::create_symlink(root / "outside/secret.mtl", root / "upload/models/m.mtl");
  fs::create_directory_symlink(root / "outside", root / "upload/textures/shared");
  write(root / "upload/models/m.obj", "mtllib m.mtl\n" + kTriangle);
  auto library = load_mesh(root / "upload/models/m.obj", confined_to(root / "upload"));
  ASSERT_FALSE(library);
  EXPECT_NE(library.error().message.find("material library \"m.mtl\" resolves to \"" +
                                         (fs::canonical(root) / "outside/secret.mtl").string()),
            std::string::npos)
      << library.error().message;

  // A texture through a symlinked folder, named by a library that is itself inside.
  fs::remove(root / "upload/models/m.mtl");
  write(root / "upload/models/m.mtl", kRedMaterial + "map_Kd ../textures/shared/secret.png\n");
  auto texture = load_mesh(root / "upload/models/m.obj", confined_to(root / "upload"));
  ASSERT_FALSE(texture);
  EXPECT_NE(texture.error().message.find("m.mtl:3:8: image \"../textures/shared/secret.png\" "
                                         "resolves to \"" +
                                         (fs::canonical(root) / "outside/secret.png").string()),
            std::string::npos)
      << texture.error().message;
}

TEST(ModelPaths, FollowsASymlinkThatStaysInsideTheConfinedFolder) {
  const fs::path root = fresh_folder("symlink_inside");
  write(root / "upload/materials/m.mtl", kRedMaterial + "map_Kd wood.png\n");
  fs::create_symlink(root / "upload/materials/m.mtl", root / "upload/models/m.mtl");
  write(root / "upload/models/m.obj", "mtllib m.mtl\n" + kTriangle);
  auto r = load_mesh(root / "upload/models/m.obj", confined_to(root / "upload"));
  ASSERT_TRUE(r) << r.error().message;
  // The map is beside the file the link leads to, the library read.
  EXPECT_EQ(r.value().mesh.materials.at(0).maps.diffuse->image,
            fs::canonical(root) / "upload/materials/wood.png");
}

TEST(ModelPaths, RefusesAModelFileOutsideTheConfinedFolderInEveryFormat) {
  const fs::path root = fresh_folder("model_file");
  for (const char* name : {"m.obj", "m.ply", "m.stl"}) {
    write(root / "outside" / name, "");
    auto r = load_mesh(root / "outside" / name, confined_to(root / "upload"));
    ASSERT_FALSE(r) << name;
    EXPECT_NE(r.error().message.find("model file \"" + (root / "outside" / name).string() +
                                     "\" resolves to"),
              std::string::npos)
        << r.error().message;
  }
}

TEST(ModelPaths, ResolvesAgainstTheNamingFilesFolder) {
  const ModelPathPolicy none;
  auto joined = resolve_model_reference("a/b", "..\\c\\.\\d.png", none);
  ASSERT_TRUE(joined);
  EXPECT_EQ(joined.value(), fs::path("a/c/d.png"));
  auto absolute = resolve_model_reference("a/b", "/x/y.png", none);
  ASSERT_TRUE(absolute);
  EXPECT_EQ(absolute.value(), fs::path("/x/y.png"));
  EXPECT_FALSE(resolve_model_reference("a", std::string("x\0y", 3), none));
}

}  // namespace
}  // namespace phong
