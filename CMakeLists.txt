cmake_minimum_required(VERSION 3.25)
project(phong VERSION 0.1.0 LANGUAGES CXX)

# Release by default: phong is a renderer, and a debug build is an explicit choice.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(PHONG_BUILD_TESTS "Build the unit and command-line tests" ON)
option(PHONG_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(PHONG_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(PHONG_BUILD_PYTHON "Build the Python module (pybind11, for /usr/bin/python3)" ON)
# What a WebAssembly build leaves out (scripts/build-web.sh, docs/web.md): the command line, the
# OpenGL reference, the PNG/EXR codecs; PHONG_BUILD_WEB adds the browser page in web/.
option(PHONG_BUILD_APPS "Build the phong command line" ON)
option(PHONG_BUILD_GL_REFERENCE "Build the OpenGL reference when OSMesa is found" ON)
option(PHONG_IMAGE_CODECS "Read and write PNG and OpenEXR files (needs libpng, libdeflate)" ON)
option(PHONG_BUILD_WEB "Build the browser page (configure with emcmake)" OFF)
# SIMD kernels: on x86-64, one per instruction set with run-time dispatch; elsewhere (or OFF),
# one kernel for the compiler's own flags, PHONG_SIMD_NATIVE_LANES wide (4 for -msimd128).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  option(PHONG_SIMD_DISPATCH "Build SSE4/AVX2/AVX-512 kernels and pick one at run time" ON)
else()
  option(PHONG_SIMD_DISPATCH "Build SSE4/AVX2/AVX-512 kernels and pick one at run time" OFF)
endif()
set(PHONG_SIMD_NATIVE_LANES 1 CACHE STRING "Lanes of the single kernel when not dispatching")

include(cmake/warnings.cmake)
include(cmake/fuzzing.cmake)

find_package(Threads REQUIRED)
if(EMSCRIPTEN)
  include(cmake/emscripten.cmake)
else()
  find_package(nlohmann_json 3.11 REQUIRED)
endif()
if(PHONG_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  find_package(Freetype REQUIRED)  # contact-sheet labels (src/sheet)
endif()
if(PHONG_IMAGE_CODECS)
  find_package(PNG REQUIRED)
  # phong writes EXR files itself; the tests read them back with OpenEXR, an independent reader.
  if(PHONG_BUILD_TESTS)
    find_package(OpenEXR 3 REQUIRED)
  endif()
endif()

if(PHONG_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# The Python module links the static libraries into a shared object, so they are position
# independent; -fno-semantic-interposition keeps the inlining a PIE executable gets.
if(PHONG_BUILD_PYTHON AND NOT EMSCRIPTEN)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-fno-semantic-interposition)
  endif()
endif()

# Modules form a DAG, enforced by target_link_libraries:
#   math <- lighting <- mesh <- raster (with image),  mesh <- scene,  scene + raster <- frontend
#   frontend <- report (the JSON objects the CLI, Python and the browser share)
#   image <- sheet (contact sheets with FreeType labels)
#   math <- texture (with image for its PNG chunk check)
add_subdirectory(src/math)
add_subdirectory(src/lighting)
add_subdirectory(src/image)
add_subdirectory(src/texture)
add_subdirectory(src/json)
add_subdirectory(src/mesh)
add_subdirectory(src/raster)
add_subdirectory(src/scene)
add_subdirectory(src/frontend)
add_subdirectory(src/report)
add_subdirectory(src/overlay)
if(PHONG_BUILD_APPS)
  add_subdirectory(src/sheet)
  add_subdirectory(apps/phong)
endif()
if(PHONG_BUILD_PYTHON AND NOT EMSCRIPTEN)
  add_subdirectory(python)
endif()
if(PHONG_BUILD_WEB)
  add_subdirectory(web)
endif()

# The OpenGL reference (docs/conformance.md) needs OSMesa; without it phong builds and tests
# everything else.
if(PHONG_BUILD_GL_REFERENCE)
  find_library(PHONG_OSMESA_LIBRARY OSMesa)
  find_path(PHONG_OSMESA_INCLUDE_DIR GL/osmesa.h)
endif()
if(PHONG_BUILD_GL_REFERENCE AND PHONG_OSMESA_LIBRARY AND PHONG_OSMESA_INCLUDE_DIR)
  add_subdirectory(tools/gl_reference)
else()
  message(STATUS "OSMesa not found: the OpenGL reference and conformance test are not built")
endif()

if(PHONG_BUILD_TESTS)
  add_subdirectory(tests)
endif()

if(PHONG_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

add_subdirectory(fuzz)
