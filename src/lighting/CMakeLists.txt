phong_add_module(lighting
  SOURCES light.cpp evaluate.cpp kernel.cpp batch.cpp pbr.cpp
  DEPENDS phong::math phong::texture
  TESTS evaluate_test.cpp batch_test.cpp)

# The lighting kernel, built once per SIMD target (scalar: F = float).
phong_add_simd_kernels(lighting shade_points.cpp SSE4_LANES 8 AVX2_LANES 16 AVX512_LANES 32)
