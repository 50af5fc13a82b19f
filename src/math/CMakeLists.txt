phong_add_module(math
  SOURCES interpolation.cpp mat.cpp numbers.cpp
  TESTS interpolation_test.cpp mat_test.cpp vec_test.cpp)
