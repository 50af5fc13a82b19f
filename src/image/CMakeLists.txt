phong_add_module(image
  SOURCES atomic_file.cpp compare.cpp png_file.cpp exr_file.cpp
  DEPENDS phong::math
  PRIVATE_DEPENDS PNG::PNG OpenEXR::OpenEXR
  TESTS image_test.cpp)
