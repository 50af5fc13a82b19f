phong_add_module(raster
  SOURCES parallel.cpp transform.cpp clip.cpp setup.cpp bin.cpp fragment.cpp rasterize.cpp
          lane_dispatch.cpp render.cpp
  DEPENDS phong::math phong::lighting phong::mesh phong::image Threads::Threads
  TESTS render_test.cpp)

# The lane kernels, built once per SIMD target into its own namespace, as the lighting kernel
# is (src/lighting/CMakeLists.txt): exact arithmetic, no contraction into fused multiply-adds.
function(phong_add_raster_lanes target lanes)
  add_library(phong_raster_lanes_${target} OBJECT lane_kernels.cpp)
  target_include_directories(phong_raster_lanes_${target} PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_compile_definitions(phong_raster_lanes_${target} PRIVATE
                             PHONG_SIMD_TARGET=${target} PHONG_SIMD_LANES=${lanes})
  target_compile_options(phong_raster_lanes_${target} PRIVATE -ffp-contract=off ${ARGN})
  set_target_properties(phong_raster_lanes_${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  phong_configure_target(phong_raster_lanes_${target})
  target_sources(phong_raster PRIVATE $<TARGET_OBJECTS:phong_raster_lanes_${target}>)
endfunction()

if(PHONG_SIMD_DISPATCH)
  target_compile_definitions(phong_raster PRIVATE PHONG_SIMD_DISPATCH=1)
  phong_add_raster_lanes(scalar 4)
  phong_add_raster_lanes(sse4 4 -msse4.2)
  phong_add_raster_lanes(avx2 8 -mavx2)
  phong_add_raster_lanes(avx512 16 -mavx512f)
else()
  target_compile_definitions(phong_raster PRIVATE PHONG_SIMD_DISPATCH=0)
  phong_add_raster_lanes(native ${PHONG_SIMD_NATIVE_LANES})
endif()
