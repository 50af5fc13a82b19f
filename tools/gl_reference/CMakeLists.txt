# The OpenGL reference renderer, built when OSMesa is installed (Debian libosmesa6-dev).
add_library(phong_gl_reference_lib gl_renderer.cpp)
target_include_directories(phong_gl_reference_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phong_gl_reference_lib PUBLIC phong::raster PRIVATE ${PHONG_OSMESA_LIBRARY})
target_include_directories(phong_gl_reference_lib PRIVATE ${PHONG_OSMESA_INCLUDE_DIR})
phong_configure_target(phong_gl_reference_lib)

add_executable(phong_gl_reference main.cpp)
target_link_libraries(phong_gl_reference PRIVATE phong_gl_reference_lib phong::frontend CLI11::CLI11)
phong_configure_target(phong_gl_reference)
