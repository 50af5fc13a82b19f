# One place for the compile options every phong target gets: warnings, and maths flags.
function(phong_configure_target target)
  # Nothing in phong reads errno after maths calls; without this, every sqrt carries a branch
  # to a libm call that only sets errno.
  target_compile_options(${target} PRIVATE -fno-math-errno)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion -Wnon-virtual-dtor)
  # GCC 12 reports false -Wrestrict overlaps in std::string concatenation at -O3 (GCC bug 105651).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(PHONG_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# A library module: public headers under include/phong/<name>/, sources and tests in src/<name>/.
function(phong_add_module name)
  cmake_parse_arguments(MOD "" "" "SOURCES;TESTS;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(phong_${name} ${MOD_SOURCES})
  add_library(phong::${name} ALIAS phong_${name})
  target_include_directories(phong_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(phong_${name} PUBLIC ${MOD_DEPENDS} PRIVATE ${MOD_PRIVATE_DEPENDS})
  phong_configure_target(phong_${name})
  if(PHONG_BUILD_TESTS AND MOD_TESTS)
    add_executable(phong_${name}_tests ${MOD_TESTS})
    target_link_libraries(phong_${name}_tests PRIVATE phong_${name} GTest::gtest_main)
    target_include_directories(phong_${name}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    phong_configure_target(phong_${name}_tests)
    gtest_discover_tests(phong_${name}_tests DISCOVERY_TIMEOUT 30)
  endif()
endfunction()

# A source built once per SIMD target into module `name`'s library, each build in its own
# namespace (PHONG_SIMD_TARGET) with its lane count (PHONG_SIMD_LANES): scalar, SSE4, AVX2 and
# AVX-512 with run-time dispatch, or one build for the compiler's own flags (docs/design.md,
# "SIMD"). Exact IEEE arithmetic on every target: no contraction into fused multiply-adds.
# SSE4_LANES, AVX2_LANES, AVX512_LANES n: those builds' lane counts (default 4, 8 and 16, one
# register; twice that is a pair of registers, side by side).
function(phong_add_simd_kernels name source)
  cmake_parse_arguments(PARSE_ARGV 2 kernel "" "SSE4_LANES;AVX2_LANES;AVX512_LANES" "")
  if(NOT kernel_SSE4_LANES)
    set(kernel_SSE4_LANES 4)
  endif()
  if(NOT kernel_AVX2_LANES)
    set(kernel_AVX2_LANES 8)
  endif()
  if(NOT kernel_AVX512_LANES)
    set(kernel_AVX512_LANES 16)
  endif()
  if(PHONG_SIMD_DISPATCH)
    target_compile_definitions(phong_${name} PRIVATE PHONG_SIMD_DISPATCH=1)
    set(variants "scalar 1" "sse4 ${kernel_SSE4_LANES} -msse4.2" "avx2 ${kernel_AVX2_LANES} -mavx2" "avx512 ${kernel_AVX512_LANES} -mavx512f -mavx512bw -mavx512dq -mavx512vl")
  else()
    target_compile_definitions(phong_${name} PRIVATE PHONG_SIMD_DISPATCH=0)
    set(variants "native ${PHONG_SIMD_NATIVE_LANES}")
  endif()
  get_filename_component(stem ${source} NAME_WE)
  foreach(variant IN LISTS variants)
    separate_arguments(variant)
    list(POP_FRONT variant target lanes)
    set(objects phong_${name}_${stem}_${target})
    add_library(${objects} OBJECT ${source})
    target_include_directories(${objects} PRIVATE ${PROJECT_SOURCE_DIR}/include)
    target_compile_definitions(${objects} PRIVATE PHONG_SIMD_TARGET=${target} PHONG_SIMD_LANES=${lanes})
    target_compile_options(${objects} PRIVATE -ffp-contract=off ${variant})
    set_target_properties(${objects} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    phong_configure_target(${objects})
    target_sources(phong_${name} PRIVATE $<TARGET_OBJECTS:${objects}>)
  endforeach()
endfunction()
