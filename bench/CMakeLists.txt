find_package(benchmark REQUIRED)
find_file(PHONG_BENCH_BUNNY_OBJ bunny.obj PATHS /usr/share/glmark2/models NO_DEFAULT_PATH REQUIRED)
add_executable(phong_render_bench render_bench.cpp)
target_link_libraries(phong_render_bench PRIVATE phong::frontend benchmark::benchmark)
target_compile_definitions(phong_render_bench PRIVATE PHONG_BUNNY_OBJ="${PHONG_BENCH_BUNNY_OBJ}")
phong_configure_target(phong_render_bench)

if(TARGET phong_gl_reference_lib)
  add_executable(phong_llvmpipe_side_by_side llvmpipe_side_by_side.cpp)
  target_link_libraries(phong_llvmpipe_side_by_side PRIVATE phong_gl_reference_lib phong::frontend phong::mesh)
  target_compile_definitions(phong_llvmpipe_side_by_side PRIVATE PHONG_BUNNY_OBJ="${PHONG_BENCH_BUNNY_OBJ}")
  phong_configure_target(phong_llvmpipe_side_by_side)
endif()

add_executable(phong_kernel_bench kernel_bench.cpp)
target_link_libraries(phong_kernel_bench PRIVATE phong::raster benchmark::benchmark)
phong_configure_target(phong_kernel_bench)

add_executable(phong_scaling_bench scaling_bench.cpp)
target_link_libraries(phong_scaling_bench PRIVATE phong::raster benchmark::benchmark)
phong_configure_target(phong_scaling_bench)

# The PNG encoder's band deflate against zlib and libdeflate (issue 32, docs/png-deflate.md): it
# reaches into src/image for the encoder's internal choice of deflate, and decodes with libpng.
if(TARGET phong_image AND PHONG_IMAGE_CODECS)
  add_executable(phong_png_deflate_bench png_deflate_bench.cpp)
  target_link_libraries(phong_png_deflate_bench PRIVATE phong::image PNG::PNG ZLIB::ZLIB)
  target_include_directories(phong_png_deflate_bench PRIVATE ${PROJECT_SOURCE_DIR}/src/image)
  phong_configure_target(phong_png_deflate_bench)
endif()
