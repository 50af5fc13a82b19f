# The Image type without files, for the WebAssembly build (no libpng, no OpenEXR): nothing that
# reads or writes an image, nor compare.cpp, which needs to_unorm8 from png_file.cpp.
if(NOT PHONG_IMAGE_CODECS)
  phong_add_module(image SOURCES atomic_file.cpp DEPENDS phong::math)
  return()
endif()
phong_add_module(image
  SOURCES atomic_file.cpp compare.cpp png_file.cpp exr_file.cpp
  DEPENDS phong::math
  PRIVATE_DEPENDS PNG::PNG OpenEXR::OpenEXR
  TESTS image_test.cpp)
