#include "atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <string>

namespace phong {

Result<bool> write_atomically(
    const std::filesystem::path& path,
    const std::function<Result<bool>(const std::filesystem::path&)>& write) {
  static std::atomic<int> counter{0};
  // Same folder as the target, so the rename cannot cross file systems.
  std::filesystem::path temp = path;
  temp += ".tmp-" + std::to_string(getpid()) + "-" + std::to_string(counter++);
  auto written = write(temp);
  std::error_code ec;
  if (!written) {
    std::filesystem::remove(temp, ec);
    return written;
  }
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    return Error{path.string() + ": cannot replace the file: " + ec.message()};
  }
  return true;
}

}  // namespace phong
