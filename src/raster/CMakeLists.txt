phong_add_module(raster
  SOURCES parallel.cpp draw_context.cpp transform.cpp light_vertices.cpp clip.cpp setup.cpp bin.cpp fragment.cpp coverage.cpp
          sample_groups.cpp shade_entries.cpp texturing.cpp resolve_general.cpp resolve_specialised.cpp
          resolve_drawn.cpp resolve_data.cpp blend.cpp tile.cpp image_rows.cpp lane_dispatch.cpp draw_order.cpp render.cpp
  DEPENDS phong::math phong::lighting phong::texture phong::mesh phong::image Threads::Threads
  TESTS parallel_test.cpp render_test.cpp coverage_test.cpp setup_test.cpp clip_test.cpp
        draw_order_test.cpp resolve_test.cpp sample_groups_test.cpp lane_kernels_test.cpp
        light_vertices_test.cpp probe_test.cpp data_aovs_test.cpp vertex_colors_test.cpp texturing_test.cpp
        texels_of_run_test.cpp alpha_test.cpp)

# The lane kernels, built once per SIMD target as the lighting kernel is (the scalar build
# uses 4 lanes of the baseline SSE2: lane_kernels.cpp).
phong_add_simd_kernels(raster lane_kernels.cpp)
