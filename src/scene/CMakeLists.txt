phong_add_module(scene
  SOURCES builtin_scene.cpp names.cpp scene_defaults.cpp scene_file.cpp world.cpp
  DEPENDS phong::math phong::lighting phong::mesh phong::json
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json
  TESTS scene_file_test.cpp)
if(TARGET phong_scene_tests)
  target_link_libraries(phong_scene_tests PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(phong_scene_tests PRIVATE PHONG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The teapot primitive's Bezier patches come from Debian's povray-examples (not from phong).
find_file(PHONG_TEAPOT_INC teapot.inc PATHS /usr/share/doc/povray/examples/advanced/teapot
          NO_DEFAULT_PATH)
if(NOT PHONG_TEAPOT_INC)
  set(PHONG_TEAPOT_INC /usr/share/doc/povray/examples/advanced/teapot/teapot.inc)
  message(STATUS "teapot.inc not found: the teapot primitive will report it missing")
endif()
target_compile_definitions(phong_scene PRIVATE PHONG_TEAPOT_PATCHES="${PHONG_TEAPOT_INC}")
if(TARGET phong_scene_tests)
  target_compile_definitions(phong_scene_tests PRIVATE PHONG_TEAPOT_PATCHES="${PHONG_TEAPOT_INC}")
endif()
