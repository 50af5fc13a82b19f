# The Phong lab: the library compiled to WebAssembly behind a page (docs/web.md). Built with
# emcmake by scripts/build-web.sh; the page and the module it loads go to PHONG_WEB_OUTPUT_DIR.
if(NOT EMSCRIPTEN)
  message(FATAL_ERROR "PHONG_BUILD_WEB needs emscripten: configure with emcmake (scripts/build-web.sh)")
endif()

set(PHONG_WEB_OUTPUT_DIR ${CMAKE_BINARY_DIR}/page CACHE PATH "Where index.html and its module go")

# The teapot's patches are read at run time (src/scene); in the browser they come from the
# module's own file system, embedded at the same path at build time (never committed).
find_file(PHONG_WEB_TEAPOT_INC teapot.inc PATHS /usr/share/doc/povray/examples/advanced/teapot
          NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH REQUIRED)

add_executable(phong_lab lab.cpp lighting_curves.cpp dropped_images.cpp bindings.cpp)
target_link_libraries(phong_lab PRIVATE phong::report phong::scene phong::frontend phong::raster phong::overlay
                                        nlohmann_json::nlohmann_json)
phong_configure_target(phong_lab)
set_target_properties(phong_lab PROPERTIES SUFFIX ".js" RUNTIME_OUTPUT_DIRECTORY ${PHONG_WEB_OUTPUT_DIR})
# The WebAssembly as its own file, phong_lab.wasm beside phong_lab.js, which the browser
# compiles while it downloads (WebAssembly.instantiateStreaming; the server must send it as
# application/wasm), with the teapot's patches embedded in it (no .data file); no threads
# (SharedArrayBuffer would need cross-origin isolation headers that a plain static server does
# not send); the loaders' exceptions caught (bad input is a value); memory grows up to 2 GiB,
# and the page's own limits (lab.cpp) keep models well below that.
target_link_options(phong_lab PRIVATE
  --bind -fexceptions -sMODULARIZE=1 -sEXPORT_NAME=createPhongModule
  -sENVIRONMENT=web -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=2GB -sFORCE_FILESYSTEM=1
  "-sEXPORTED_RUNTIME_METHODS=['FS']"
  "--embed-file=${PHONG_WEB_TEAPOT_INC}@${PHONG_WEB_TEAPOT_INC}")

foreach(page_file index.html lab.js figures.js lab.css)
  configure_file(page/${page_file} ${PHONG_WEB_OUTPUT_DIR}/${page_file} COPYONLY)
endforeach()

# Emscripten's exceptions are JavaScript calls around every call that may throw: ruinous in the
# raster loop. Only the loaders and the JSON code throw and catch (bad input is a value made
# from a caught exception); the maths, lighting and raster modules never do, so they are
# compiled without exceptions.
foreach(module phong_math phong_lighting phong_lighting_shade_points_native phong_raster
               phong_raster_lane_kernels_native phong_image)
  if(TARGET ${module})
    target_compile_options(${module} PRIVATE -fno-exceptions)
  endif()
endforeach()
