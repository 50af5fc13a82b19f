phong_add_module(frontend
  SOURCES prepared_scene.cpp render_overrides.cpp model_scene.cpp scene_edits.cpp scene_source.cpp pinhole_camera.cpp
          shading_query.cpp
  DEPENDS phong::scene phong::raster
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json
  TESTS render_overrides_test.cpp pinhole_camera_test.cpp model_scene_test.cpp scene_edits_test.cpp shading_query_test.cpp)
