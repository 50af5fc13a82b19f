phong_add_module(frontend
  SOURCES frame.cpp shading_query.cpp
  DEPENDS phong::scene phong::raster)
