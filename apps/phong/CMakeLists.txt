add_executable(phong
  main.cpp process_memory.cpp cli_support.cpp argument_checks.cpp scene_flags.cpp frame_batch.cpp
  render_setup.cpp json_summary.cpp progress.cpp cmd_compare.cpp cmd_explain.cpp cmd_interpolate.cpp cmd_render.cpp cmd_shade.cpp
  cmd_sweep.cpp cmd_validate.cpp)
target_link_libraries(phong PRIVATE phong::math phong::lighting phong::scene phong::raster phong::image phong::frontend phong::report
                                    phong::sheet phong::overlay CLI11::CLI11 nlohmann_json::nlohmann_json)
phong_configure_target(phong)
# The version is written once, in the top-level project(); Python's phong.__version__ is it too.
target_compile_definitions(phong PRIVATE PHONG_VERSION="${PROJECT_VERSION}")

# `cmake --install build` puts phong in <prefix>/bin (/usr/local/bin by default), on PATH.
include(GNUInstallDirs)
install(TARGETS phong RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
