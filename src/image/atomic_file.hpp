// Writing a file so that readers see either the old file or the complete new one.
#pragma once

#include "phong/result.hpp"

#include <filesystem>
#include <functional>

namespace phong {

// Calls write(temp_path), then renames temp_path over path; on any failure removes the temporary.
Result<bool> write_atomically(const std::filesystem::path& path,
                              const std::function<Result<bool>(const std::filesystem::path&)>& write);

}  // namespace phong
