phong_add_module(math
  SOURCES interpolation.cpp mat.cpp numbers.cpp srgb.cpp
  TESTS fast_pow_test.cpp interpolation_test.cpp mat_test.cpp srgb_test.cpp vec_test.cpp)
