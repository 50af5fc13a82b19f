phong_add_module(frontend
  SOURCES frame.cpp model_scene.cpp scene_edits.cpp shading_query.cpp
  DEPENDS phong::scene phong::raster
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json
  TESTS model_scene_test.cpp scene_edits_test.cpp)
