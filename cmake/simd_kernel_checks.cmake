# The per-target SIMD kernels of phong_add_simd_kernels (cmake/warnings.cmake): which object
# libraries they are, and the test that none of them defines a symbol the linker could take for
# another file's copy (phong_add_simd_kernels compiles them optimised in every configuration).
# Included from tests/CMakeLists.txt, once src/ has made every kernel.
#
# The hazard: an object compiled with -msse4.2, -mavx2 or -mavx512f that emits an
# inline function or template instantiation of a shared header out of line (phong::select,
# std::span<phong::Light const>::begin, ...) emits a weak (COMDAT) symbol; the linker keeps one
# copy of each for the whole program, and if it keeps the AVX-512 one, every file calling it
# runs AVX-512 instructions, on a processor that may have none. A kernel object may therefore
# define only symbols of its target's "world": names that mention its target's namespace
# (phong::simd::<target> of lanes.hpp and shade_points.cpp, phong::raster::<target> of
# lane_kernels.cpp). No other object can define those: their types and functions exist only
# where PHONG_SIMD_TARGET=<target>, in that target's kernel objects, all compiled with the same
# flags. That covers std:: and phong:: templates instantiated with a target's types, whose
# mangled names include them. The test checks that second point too.

# The kernel objects of the instruction sets beyond the baseline, in `out`: every OBJECT library
# with PHONG_SIMD_TARGET=<target> among its definitions, except scalar and native. Those two are
# compiled for the instruction set of every other file (scalar: x86-64's baseline; native: the
# compiler's own flags, the one kernel of a build without dispatch), so whichever copy the
# linker keeps runs wherever the program runs. (Their one extra flag, -ffp-contract=off, changes
# no instruction set; on x86-64's baseline, which has no fused multiply-add, no code either.)
function(phong_simd_kernel_objects out)
  set(found)
  set(directories ${PROJECT_SOURCE_DIR})
  while(directories)
    list(POP_FRONT directories directory)
    get_property(subdirectories DIRECTORY ${directory} PROPERTY SUBDIRECTORIES)
    list(APPEND directories ${subdirectories})
    get_property(targets DIRECTORY ${directory} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(target IN LISTS targets)
      get_target_property(type ${target} TYPE)
      if(NOT type STREQUAL "OBJECT_LIBRARY")
        continue()
      endif()
      get_target_property(definitions ${target} COMPILE_DEFINITIONS)
      foreach(definition IN LISTS definitions)
        if(definition MATCHES "^PHONG_SIMD_TARGET=(.+)$" AND
           NOT CMAKE_MATCH_1 MATCHES "^(scalar|native)$")
          list(APPEND found ${target})
        endif()
      endforeach()
    endforeach()
  endwhile()
  set(${out} ${found} PARENT_SCOPE)
endfunction()

# The test, simd_kernel_symbols (tests/simd_kernel_symbols.sh): nm on this build's kernel
# objects, and on the libraries holding them for the other direction.
function(phong_add_simd_kernel_symbol_test)
  phong_simd_kernel_objects(objects)
  if(NOT objects)
    return()  # one kernel for the compiler's own flags: nothing to check
  endif()
  set(arguments)
  set(kernel_sources)
  foreach(objects_target IN LISTS objects)
    get_target_property(definitions ${objects_target} COMPILE_DEFINITIONS)
    list(FILTER definitions INCLUDE REGEX "^PHONG_SIMD_TARGET=")
    string(REPLACE "PHONG_SIMD_TARGET=" "" target "${definitions}")
    list(APPEND arguments "${target}=$<TARGET_OBJECTS:${objects_target}>")
    get_target_property(sources ${objects_target} SOURCES)
    foreach(source IN LISTS sources)
      get_filename_component(name ${source} NAME)
      list(APPEND kernel_sources ${name})
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES kernel_sources)
  # The libraries the kernels are linked into, whose other members must not define a target's
  # symbols (the archives name each member after its source: shade_points.cpp.o).
  set(libraries)
  foreach(library IN ITEMS phong_lighting phong_raster)
    if(TARGET ${library})
      list(APPEND libraries "$<TARGET_FILE:${library}>")
    endif()
  endforeach()
  string(REPLACE ";" "," kernel_sources "${kernel_sources}")
  find_program(PHONG_CXXFILT NAMES c++filt llvm-cxxfilt REQUIRED)
  add_test(NAME simd_kernel_symbols
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/simd_kernel_symbols.sh ${CMAKE_NM}
                   ${PHONG_CXXFILT} ${arguments} --libraries ${kernel_sources} ${libraries})
endfunction()
