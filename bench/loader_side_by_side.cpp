// phong's model loaders against Assimp's importer on the same files, in one run, alternating
// A B A B, the files already in the page cache: the median seconds of each, as the file's MB/s
// (10^6 bytes) and triangles/s, and their ratio. Assimp is asked for what phong's loaders return,
// indexed triangles (aiProcess_Triangulate); an STL gets a second Assimp row with its corners
// joined (aiProcess_JoinIdenticalVertices), since phong welds them and Assimp's STL importer
// alone does not. The files are the arguments (default: the bunny OBJ);
// scripts/make-big-models.py writes the big PLY and STL that docs/performance.md measures.
// --phong-only times phong's loader alone (to profile it).
//   build/bench/phong_loader_side_by_side [--runs N] [--phong-only] [FILE...]
#include "phong/mesh/load.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace phong {
namespace {

struct Timed {
  double seconds = 0;
  std::size_t triangles = 0;
};

// Triangles read, or 0 when the loader refused the file.
std::size_t phong_load(const std::string& path) {
  auto r = load_mesh(path);
  if (!r) {
    std::fprintf(stderr, "phong: %s\n", r.error().message.c_str());
    return 0;
  }
  return r.value().mesh.triangle_count();
}

std::size_t assimp_load(const std::string& path, unsigned flags) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (!scene) {
    std::fprintf(stderr, "assimp: %s: %s\n", path.c_str(), importer.GetErrorString());
    return 0;
  }
  std::size_t triangles = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) triangles += scene->mMeshes[m]->mNumFaces;
  return triangles;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

using Loader = std::function<std::size_t()>;

// Runs a and b alternately `runs` times each; the median time of each.
std::pair<Timed, Timed> alternate(const Loader& a, const Loader& b, int runs) {
  std::vector<double> ta, tb;
  Timed ra, rb;
  for (int i = 0; i < runs; ++i)
    for (auto [loader, times, result] : {std::tuple{&a, &ta, &ra}, std::tuple{&b, &tb, &rb}}) {
      auto start = std::chrono::steady_clock::now();
      result->triangles = (*loader)();
      times->push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
  ra.seconds = median(ta), rb.seconds = median(tb);
  return {ra, rb};
}

std::string extension_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace
}  // namespace phong

int main(int argc, char** argv) {
  using namespace phong;
  int runs = 5;
  bool phong_only = false;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc)
      runs = std::max(1, std::atoi(argv[++i]));
    else if (std::strcmp(argv[i], "--phong-only") == 0)
      phong_only = true;
    else
      files.push_back(argv[i]);
  }
  if (files.empty()) files.push_back(PHONG_BUNNY_OBJ);

  std::printf("%-24s %-22s %9s %10s %9s %10s %9s %7s\n", "file", "assimp steps", "MB", "triangles",
              "phong s", "assimp s", "ratio", "");
  std::printf("%-24s %-22s %9s %10s %9s %10s %9s\n", "", "", "", "", "MB/s", "MB/s", "");
  for (const std::string& path : files) {
    std::error_code ec;
    const double mb = double(std::filesystem::file_size(path, ec)) / 1e6;
    if (ec) {
      std::fprintf(stderr, "%s: %s\n", path.c_str(), ec.message().c_str());
      return 1;
    }
    if (phong_only) {
      std::vector<double> times;
      for (int r = 0; r < runs; ++r) {
        auto start = std::chrono::steady_clock::now();
        if (phong_load(path) == 0) return 1;
        times.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      }
      std::printf("%-24s phong %.3f s (%.0f MB/s)\n", path.c_str(), median(times),
                  mb / median(times));
      continue;
    }
    std::vector<std::pair<std::string, unsigned>> assimp_steps = {
        {"Triangulate", aiProcess_Triangulate}};
    if (extension_of(path) == ".stl")
      assimp_steps.push_back(
          {"Triangulate+JoinIdent", aiProcess_Triangulate | aiProcess_JoinIdenticalVertices});
    for (const auto& [steps, flags] : assimp_steps) {
      auto [p, a] = alternate([&] { return phong_load(path); },
                              [&, flags = flags] { return assimp_load(path, flags); }, runs);
      if (p.triangles == 0 || a.triangles == 0) return 1;
      const std::string name = std::filesystem::path(path).filename().string();
      std::printf("%-24s %-22s %9.1f %10zu %9.3f %10.3f %8.1fx\n", name.c_str(), steps.c_str(), mb,
                  p.triangles, p.seconds, a.seconds, a.seconds / p.seconds);
      std::printf("%-24s %-22s %9s %10zu %9.0f %10.0f   (Mtriangles/s: phong %.1f, assimp %.1f)\n",
                  "", "", "", a.triangles, mb / p.seconds, mb / a.seconds,
                  double(p.triangles) / p.seconds / 1e6, double(a.triangles) / a.seconds / 1e6);
    }
  }
  return 0;
}
