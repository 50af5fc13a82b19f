phong_add_module(raster
  SOURCES parallel.cpp transform.cpp clip.cpp setup.cpp bin.cpp fragment.cpp rasterize.cpp
          render.cpp
  DEPENDS phong::math phong::lighting phong::mesh phong::image Threads::Threads
  TESTS render_test.cpp)
