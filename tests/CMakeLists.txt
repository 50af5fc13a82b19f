# Cross-module tests: the command line as a user runs it, on real model files.
find_file(PHONG_BUNNY_OBJ bunny.obj PATHS /usr/share/glmark2/models NO_DEFAULT_PATH REQUIRED)
find_path(PHONG_ASSIMP_MODELS OBJ/box.obj PATHS /usr/share/assimp/models NO_DEFAULT_PATH REQUIRED)

add_executable(phong_cli_tests cli_test.cpp render_cli_test.cpp
  output_cli_test.cpp encoding_cli_test.cpp background_cli_test.cpp)
# OpenEXR reads the command's EXR files, independently of phong's writer.
target_link_libraries(phong_cli_tests PRIVATE phong::image phong::texture phong::frontend GTest::gtest_main
                                              nlohmann_json::nlohmann_json OpenEXR::OpenEXR)
target_compile_definitions(phong_cli_tests PRIVATE
  PHONG_EXE="$<TARGET_FILE:phong>"
  PHONG_TEST_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes"
  PHONG_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  PHONG_BUNNY_OBJ="${PHONG_BUNNY_OBJ}"
  PHONG_ASSIMP_MODELS="${PHONG_ASSIMP_MODELS}")
add_dependencies(phong_cli_tests phong)
phong_configure_target(phong_cli_tests)
gtest_discover_tests(phong_cli_tests DISCOVERY_TIMEOUT 30)

# Models, --set, sweeps, shards, turntables and the examples (issue 10).
add_executable(phong_model_cli_tests model_cli_test.cpp viewer_cli_test.cpp)
target_link_libraries(phong_model_cli_tests PRIVATE phong::image phong::sheet GTest::gtest_main
                                                    nlohmann_json::nlohmann_json)
target_compile_definitions(phong_model_cli_tests PRIVATE
  PHONG_EXE="$<TARGET_FILE:phong>"
  PHONG_TEST_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes"
  PHONG_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  PHONG_BUNNY_OBJ="${PHONG_BUNNY_OBJ}"
  PHONG_ASSIMP_MODELS="${PHONG_ASSIMP_MODELS}")
add_dependencies(phong_model_cli_tests phong)
phong_configure_target(phong_model_cli_tests)
gtest_discover_tests(phong_model_cli_tests DISCOVERY_TIMEOUT 30)

# glTF assets through the command line: KHR_lights_punctual, the assimp-testmodels files.
add_executable(phong_gltf_cli_tests gltf_cli_test.cpp)
target_link_libraries(phong_gltf_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(phong_gltf_cli_tests PRIVATE
  PHONG_EXE="$<TARGET_FILE:phong>"
  PHONG_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  PHONG_TEST_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes"
  PHONG_ASSIMP_MODELS="${PHONG_ASSIMP_MODELS}")
add_dependencies(phong_gltf_cli_tests phong)
phong_configure_target(phong_gltf_cli_tests)
gtest_discover_tests(phong_gltf_cli_tests DISCOVERY_TIMEOUT 30)

if(TARGET phong_gl_reference)
  add_executable(phong_gl_reference_cli_tests gl_reference_cli_test.cpp)
  target_link_libraries(phong_gl_reference_cli_tests PRIVATE GTest::gtest_main
                                                             nlohmann_json::nlohmann_json)
  target_compile_definitions(phong_gl_reference_cli_tests PRIVATE
    PHONG_EXE="$<TARGET_FILE:phong>"
    PHONG_GL_REFERENCE_EXE="$<TARGET_FILE:phong_gl_reference>"
    PHONG_TEST_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes"
    PHONG_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  add_dependencies(phong_gl_reference_cli_tests phong phong_gl_reference)
  phong_configure_target(phong_gl_reference_cli_tests)
  gtest_discover_tests(phong_gl_reference_cli_tests DISCOVERY_TIMEOUT 30)
endif()

if(TARGET phong_gl_reference_lib)
  add_executable(phong_conformance_tests conformance_test.cpp)
  target_link_libraries(phong_conformance_tests PRIVATE phong_gl_reference_lib phong::raster phong::mesh
                                                        GTest::gtest_main)
  target_compile_definitions(phong_conformance_tests PRIVATE PHONG_BUNNY_OBJ="${PHONG_BUNNY_OBJ}")
  phong_configure_target(phong_conformance_tests)
  gtest_discover_tests(phong_conformance_tests TEST_PREFIX "conformance." DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600)

  # The texture sampler against llvmpipe's (docs/textures.md).
  add_executable(phong_texture_conformance_tests texture_conformance_test.cpp)
  target_link_libraries(phong_texture_conformance_tests PRIVATE phong::texture GTest::gtest_main
                                                                ${PHONG_OSMESA_LIBRARY})
  target_include_directories(phong_texture_conformance_tests PRIVATE ${PHONG_OSMESA_INCLUDE_DIR})
  phong_configure_target(phong_texture_conformance_tests)
  gtest_discover_tests(phong_texture_conformance_tests TEST_PREFIX "texture_conformance."
                       DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

# The per-target SIMD kernels define no symbol another file could link to in their place:
# optimised in every configuration, and checked with nm (cmake/simd_kernel_checks.cmake).
include(${PROJECT_SOURCE_DIR}/cmake/simd_kernel_checks.cmake)
phong_add_simd_kernel_symbol_test()

# Every C++ file the repository holds is laid out as .clang-format says (clang-format 14, Debian
# 12's; another version lays some lines out differently, so the check needs this one).
find_program(PHONG_CLANG_FORMAT NAMES clang-format-14)
find_program(PHONG_GIT NAMES git)
if(PHONG_CLANG_FORMAT AND PHONG_GIT AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  add_test(NAME clang_format
           COMMAND bash -c "'${PHONG_GIT}' ls-files -z '*.cpp' '*.hpp' '*.h' | xargs -0 '${PHONG_CLANG_FORMAT}' --dry-run --Werror"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
