# The Image type without files, for the WebAssembly build (no libpng, no libdeflate): nothing that
# reads or writes an image file.
if(NOT PHONG_IMAGE_CODECS)
  phong_add_module(image SOURCES atomic_file.cpp pixel_memory.cpp unorm.cpp DEPENDS phong::math)
  return()
endif()

# libdeflate 1.14 (Debian 12) ships no CMake package: found by header and library.
find_path(PHONG_LIBDEFLATE_INCLUDE_DIR libdeflate.h REQUIRED)
find_library(PHONG_LIBDEFLATE_LIBRARY deflate REQUIRED)
find_package(ZLIB REQUIRED)
find_package(JPEG REQUIRED)

phong_add_module(image
  SOURCES atomic_file.cpp pixel_memory.cpp unorm.cpp compare.cpp deflate_pieces.cpp exr_encode.cpp
          image_writer.cpp jpeg_encode.cpp png_chunks.cpp png_encode.cpp png_read.cpp workers.cpp exr_zip.cpp
  DEPENDS phong::math
  PRIVATE_DEPENDS PNG::PNG ZLIB::ZLIB JPEG::JPEG ${PHONG_LIBDEFLATE_LIBRARY}
  TESTS image_test.cpp codec_test.cpp jpeg_test.cpp deflate_pieces_test.cpp image_fault_test.cpp)
target_include_directories(phong_image PRIVATE ${PHONG_LIBDEFLATE_INCLUDE_DIR})
if(TARGET phong_image_tests)
  # The tests decode with the libraries directly, independently of phong's reader and writers
  # (OpenEXR is linked into the tests alone: phong's EXR writer is its own, exr_encode.cpp).
  target_link_libraries(phong_image_tests PRIVATE PNG::PNG OpenEXR::OpenEXR ZLIB::ZLIB JPEG::JPEG ${PHONG_LIBDEFLATE_LIBRARY})
  target_include_directories(phong_image_tests PRIVATE ${PHONG_LIBDEFLATE_INCLUDE_DIR})
  # The test fixtures shared with the command-line tests (tests/support/: the full-disk tmpfs).
  target_include_directories(phong_image_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endif()
