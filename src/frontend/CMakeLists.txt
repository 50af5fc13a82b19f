phong_add_module(frontend
  SOURCES frame.cpp
  DEPENDS phong::scene phong::raster)
