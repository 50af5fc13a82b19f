phong_add_module(lighting
  SOURCES light.cpp evaluate.cpp
  DEPENDS phong::math
  TESTS evaluate_test.cpp)
