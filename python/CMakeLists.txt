# The Python module: a package phong (build/python/phong) around the extension phong._phong,
# for the system interpreter /usr/bin/python3 whose Debian packages (numpy, pytest, dask) the
# tests and examples use.
if(NOT Python3_EXECUTABLE)
  find_program(PHONG_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
  set(Python3_EXECUTABLE "${PHONG_SYSTEM_PYTHON3}" CACHE FILEPATH "The Python the module is for")
endif()
set(Python_EXECUTABLE "${Python3_EXECUTABLE}")
find_package(Python3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "The Python module needs python3-dev and pybind11-dev "
                      "(scripts/install-deps.sh installs them), or -DPHONG_BUILD_PYTHON=OFF")
endif()

set(PHONG_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/phong)
pybind11_add_module(phong_python MODULE
  src/module.cpp src/arrays.cpp src/strided_rows.cpp src/scene_input.cpp src/shade_binding.cpp
  src/render_binding.cpp src/camera_argument.cpp src/mesh_binding.cpp src/interpolation_binding.cpp)
target_link_libraries(phong_python PRIVATE phong::report phong::frontend)
set_target_properties(phong_python PROPERTIES
  OUTPUT_NAME _phong
  LIBRARY_OUTPUT_DIRECTORY ${PHONG_PYTHON_PACKAGE_DIR})
phong_configure_target(phong_python)
# phong.__version__: the top-level project()'s version, as `phong --version` prints it.
target_compile_definitions(phong_python PRIVATE PHONG_VERSION="${PROJECT_VERSION}")

# The pure-Python files sit beside the extension, so build/python is importable as it is.
set(PHONG_PYTHON_FILES __init__.py __init__.pyi py.typed)
foreach(file ${PHONG_PYTHON_FILES})
  add_custom_command(OUTPUT ${PHONG_PYTHON_PACKAGE_DIR}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/phong/${file} ${PHONG_PYTHON_PACKAGE_DIR}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/phong/${file})
  list(APPEND PHONG_PYTHON_COPIES ${PHONG_PYTHON_PACKAGE_DIR}/${file})
endforeach()
add_custom_target(phong_python_files ALL DEPENDS ${PHONG_PYTHON_COPIES})
add_dependencies(phong_python phong_python_files)

# Where pip would put a module for this Python, relative to the install prefix, so that
# `cmake --install build --prefix DIR` puts it under DIR: Debian's interpreter installs local
# modules in /usr/local/lib/python3.X/dist-packages (its "posix_local" scheme; /usr/lib/python3
# belongs to dpkg), so the default prefix /usr/local gives that folder; a venv's interpreter
# gives lib/python3.X/site-packages under its own prefix.
execute_process(COMMAND ${Python3_EXECUTABLE} -c
  "import os, sys, sysconfig; local = sysconfig.get_default_scheme() == 'posix_local'; print(os.path.relpath(sysconfig.get_path('platlib'), '/usr/local' if local else sys.prefix))"
  OUTPUT_VARIABLE PHONG_PYTHON_PLATLIB OUTPUT_STRIP_TRAILING_WHITESPACE)
set(PHONG_PYTHON_INSTALL_DIR "${PHONG_PYTHON_PLATLIB}" CACHE PATH
    "Where cmake --install puts phong (relative: under the install prefix)")
install(TARGETS phong_python LIBRARY DESTINATION ${PHONG_PYTHON_INSTALL_DIR}/phong)
install(FILES ${PHONG_PYTHON_COPIES} DESTINATION ${PHONG_PYTHON_INSTALL_DIR}/phong)

if(PHONG_BUILD_TESTS)
  add_subdirectory(tests)
endif()
