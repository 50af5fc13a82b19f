// libFuzzer target: the PNG reader behind `phong compare`. read_png takes a path, so each input
// is written to one temporary file per process first.
#include "phong/image/image.hpp"
#include "promises.hpp"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>

namespace {

const std::filesystem::path& input_path() {
  static const std::filesystem::path path = [] {
    auto p = std::filesystem::temp_directory_path() /
             ("phong-png-fuzzer-" + std::to_string(::getpid()) + ".png");
    std::atexit([] { std::remove(input_path().c_str()); });
    return p;
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace phong;
  const std::filesystem::path& path = input_path();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  fuzz::require(f != nullptr, "the fuzzer can write its temporary file");
  fuzz::require(std::fwrite(data, 1, size, f) == size && std::fclose(f) == 0,
                "the fuzzer can write its temporary file");
  auto r = read_png(path);
  if (!r) {
    fuzz::check_error(r.error(), path.string());
    return 0;
  }
  const Image& image = r.value();
  fuzz::require(image.width > 0 && image.height > 0, "a read image is not empty");
  fuzz::require(image.pixels.size() == std::size_t(image.width) * std::size_t(image.height),
                "pixel count is width x height");
  for (const Color& c : image.pixels)
    fuzz::require(
        all_finite(c) && c.r >= 0 && c.r <= 1 && c.g >= 0 && c.g <= 1 && c.b >= 0 && c.b <= 1,
        "every channel is in [0, 1]");
  return 0;
}
