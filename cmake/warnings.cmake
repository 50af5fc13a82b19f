# One place for the compile options every phong target gets: warnings, and maths flags.
function(phong_configure_target target)
  # Nothing in phong reads errno after maths calls; without this, every sqrt carries a branch
  # to a libm call that only sets errno.
  target_compile_options(${target} PRIVATE -fno-math-errno)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion -Wnon-virtual-dtor)
  # GCC 12 reports false -Wrestrict overlaps in std::string concatenation at -O3 (GCC bug 105651).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(PHONG_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# A library module: public headers under include/phong/<name>/, sources and tests in src/<name>/.
function(phong_add_module name)
  cmake_parse_arguments(MOD "" "" "SOURCES;TESTS;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(phong_${name} ${MOD_SOURCES})
  add_library(phong::${name} ALIAS phong_${name})
  target_include_directories(phong_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include
                                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(phong_${name} PUBLIC ${MOD_DEPENDS} PRIVATE ${MOD_PRIVATE_DEPENDS})
  phong_configure_target(phong_${name})
  if(PHONG_BUILD_TESTS AND MOD_TESTS)
    add_executable(phong_${name}_tests ${MOD_TESTS})
    target_link_libraries(phong_${name}_tests PRIVATE phong_${name} GTest::gtest_main)
    target_include_directories(phong_${name}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    phong_configure_target(phong_${name}_tests)
    gtest_discover_tests(phong_${name}_tests DISCOVERY_TIMEOUT 30)
  endif()
endfunction()
