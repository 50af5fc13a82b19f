phong_add_module(math
  SOURCES interpolation.cpp
  TESTS interpolation_test.cpp vec_test.cpp)
