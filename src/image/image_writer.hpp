// The writers behind write_image, with the file-system calls as a parameter: the seam the
// fault-injection tests use (image_fault_test.cpp).
#pragma once

#include "phong/image/atomic_file.hpp"
#include "phong/image/image.hpp"

namespace phong {

Result<bool> write_image_with(const std::filesystem::path& path, const Image& image,
                              const WriteOptions& options, const FileCalls& calls);

}  // namespace phong
