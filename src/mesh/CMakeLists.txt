phong_add_module(mesh
  SOURCES mesh.cpp primitives.cpp
  DEPENDS phong::math phong::lighting
  TESTS mesh_test.cpp)
