# pytest from Debian (python3-pytest) on the package in build/python, one ctest entry per file
# so ctest --parallel spreads them. The command line is there to compare against.
set(PHONG_PYTEST_FILES test_shade.py test_render.py test_interpolation.py test_errors.py
                       test_examples.py test_processes.py test_models.py
                       test_shade_numpy.py test_cameras.py test_data_aovs.py)
foreach(file ${PHONG_PYTEST_FILES})
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${name} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PHONG_EXE=$<TARGET_FILE:phong>;PHONG_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 600)
endforeach()

# The packaging tests (pip into a venv, a wheel, cmake --install) reuse this build tree and take
# a minute or two: run once, from the Release tree only (the Debug tree would repeat them).
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_test(NAME python.test_packaging
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_packaging.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.test_packaging PROPERTIES
    ENVIRONMENT "PHONG_BUILD_DIR=${PROJECT_BINARY_DIR};PHONG_EXE=$<TARGET_FILE:phong>;PHONG_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1"
    LABELS slow TIMEOUT 900)
endif()
