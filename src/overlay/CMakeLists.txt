# Overlays over a finished 8-bit frame: the wireframe and the axes gizmo, for the command line's
# --overlay and the page's wireframe box.
phong_add_module(overlay
  SOURCES wireframe.cpp axes.cpp
  DEPENDS phong::raster phong::mesh phong::image
  TESTS overlay_test.cpp)
