phong_add_module(scene
  SOURCES builtin_scene.cpp json_reader.cpp names.cpp scene_file.cpp world.cpp
  DEPENDS phong::math phong::lighting phong::mesh
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json
  TESTS scene_file_test.cpp)
if(TARGET phong_scene_tests)
  target_link_libraries(phong_scene_tests PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(phong_scene_tests PRIVATE PHONG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
