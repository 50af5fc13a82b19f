phong_add_module(lighting
  SOURCES light.cpp evaluate.cpp kernel.cpp batch.cpp
  DEPENDS phong::math
  TESTS evaluate_test.cpp batch_test.cpp)

# The lighting kernel, built once per SIMD target into its own namespace (docs/design.md,
# "SIMD"). Exact IEEE arithmetic on every target: no contraction into fused multiply-adds.
function(phong_add_lighting_kernel target lanes)
  add_library(phong_lighting_kernel_${target} OBJECT shade_points.cpp)
  target_include_directories(phong_lighting_kernel_${target} PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_compile_definitions(phong_lighting_kernel_${target} PRIVATE
                             PHONG_SIMD_TARGET=${target} PHONG_SIMD_LANES=${lanes})
  target_compile_options(phong_lighting_kernel_${target} PRIVATE -ffp-contract=off ${ARGN})
  set_target_properties(phong_lighting_kernel_${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  phong_configure_target(phong_lighting_kernel_${target})
  target_sources(phong_lighting PRIVATE $<TARGET_OBJECTS:phong_lighting_kernel_${target}>)
endfunction()

if(PHONG_SIMD_DISPATCH)
  target_compile_definitions(phong_lighting PRIVATE PHONG_SIMD_DISPATCH=1)
  phong_add_lighting_kernel(scalar 1)
  phong_add_lighting_kernel(sse4 4 -msse4.2)
  phong_add_lighting_kernel(avx2 8 -mavx2)
  phong_add_lighting_kernel(avx512 16 -mavx512f)
else()
  # One kernel for the flags the compiler was given (e.g. em++ -msimd128: 4 lanes).
  target_compile_definitions(phong_lighting PRIVATE PHONG_SIMD_DISPATCH=0)
  phong_add_lighting_kernel(native ${PHONG_SIMD_NATIVE_LANES})
endif()
