phong_add_module(mesh
  SOURCES mesh.cpp mtl_map.cpp primitives.cpp text_scan.cpp triangulate.cpp obj.cpp ply.cpp stl.cpp teapot.cpp
  DEPENDS phong::math phong::lighting
  TESTS mesh_test.cpp load_test.cpp)
