phong_add_module(mesh
  SOURCES mesh.cpp vertex_welder.cpp model_paths.cpp mtl_map.cpp primitives.cpp text_scan.cpp triangulate.cpp obj.cpp ply.cpp stl.cpp stl_weld.cpp teapot.cpp
          gltf_document.cpp gltf_material.cpp gltf.cpp
  DEPENDS phong::math phong::lighting
  PRIVATE_DEPENDS phong::json
  TESTS mesh_test.cpp load_test.cpp model_paths_test.cpp obj_numbers_test.cpp stl_weld_test.cpp gltf_test.cpp)
if(TARGET phong_mesh_tests)
  # Real files nobody here wrote (Debian's assimp-testmodels), for the loaders' tests.
  find_path(PHONG_ASSIMP_MODELS OBJ/box.obj PATHS /usr/share/assimp/models NO_DEFAULT_PATH REQUIRED)
  target_compile_definitions(phong_mesh_tests PRIVATE PHONG_ASSIMP_MODELS="${PHONG_ASSIMP_MODELS}")
  target_link_libraries(phong_mesh_tests PRIVATE nlohmann_json::nlohmann_json)
  # The test fixtures shared with the command-line tests (tests/support/: base64 for data: URIs).
  target_include_directories(phong_mesh_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endif()
