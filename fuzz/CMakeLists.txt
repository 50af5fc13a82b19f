# Fuzzing (docs/reliability.md). The regression test, which replays every input the fuzzers
# found a problem with, is an ordinary test; the libFuzzer targets are built only with
# -DPHONG_BUILD_FUZZERS=ON (cmake/fuzzing.cmake), and scripts/fuzz.sh builds and runs them.
if(PHONG_BUILD_TESTS)
  add_executable(phong_fuzz_regression_tests regression_test.cpp)
  target_link_libraries(phong_fuzz_regression_tests PRIVATE phong::mesh phong::scene phong::image
                                                            phong::texture GTest::gtest_main)
  target_compile_definitions(phong_fuzz_regression_tests PRIVATE
    PHONG_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/regressions")
  phong_configure_target(phong_fuzz_regression_tests)
  gtest_discover_tests(phong_fuzz_regression_tests DISCOVERY_TIMEOUT 30)
endif()

if(NOT PHONG_BUILD_FUZZERS)
  return()
endif()

add_custom_target(phong_fuzzers)

function(phong_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;DEPENDS;DEFINITIONS;INCLUDES" ${ARGN})
  add_executable(fuzz_${name} ${F_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE ${F_DEPENDS})
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${F_INCLUDES})
  target_compile_definitions(fuzz_${name} PRIVATE ${F_DEFINITIONS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(phong_fuzzers fuzz_${name})
endfunction()

phong_add_fuzzer(obj SOURCES obj_fuzzer.cpp DEPENDS phong::mesh)
phong_add_fuzzer(mtl SOURCES mtl_fuzzer.cpp DEPENDS phong::mesh)
foreach(format ascii binary_little_endian binary_big_endian)
  phong_add_fuzzer(ply_${format} SOURCES ply_fuzzer.cpp DEPENDS phong::mesh
                   DEFINITIONS PHONG_PLY_FORMAT="${format}")
endforeach()
phong_add_fuzzer(stl SOURCES stl_fuzzer.cpp DEPENDS phong::mesh)
phong_add_fuzzer(gltf SOURCES gltf_fuzzer.cpp DEPENDS phong::mesh)
phong_add_fuzzer(glb SOURCES gltf_fuzzer.cpp DEPENDS phong::mesh DEFINITIONS PHONG_GLB)
phong_add_fuzzer(scene SOURCES scene_fuzzer.cpp DEPENDS phong::scene)
phong_add_fuzzer(png SOURCES png_fuzzer.cpp DEPENDS phong::image)
phong_add_fuzzer(texture SOURCES texture_fuzzer.cpp DEPENDS phong::texture)
# parse_vector lives with the command line, which is not a library: compile its source here.
phong_add_fuzzer(vector SOURCES vector_fuzzer.cpp ${PROJECT_SOURCE_DIR}/apps/phong/cli_support.cpp
                 DEPENDS phong::math phong::image phong::report nlohmann_json::nlohmann_json
                 INCLUDES ${PROJECT_SOURCE_DIR}/apps/phong)
phong_add_fuzzer(image_size SOURCES image_size_fuzzer.cpp DEPENDS phong::frontend)
