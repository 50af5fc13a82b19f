# The libFuzzer build (fuzz/, docs/reliability.md): clang only. Every phong library is then
# compiled with coverage instrumentation and ASan + UBSan (stopping at the first report), and
# libstdc++'s own bounds checks, so a fuzz target sees into the loaders it drives.
option(PHONG_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(PHONG_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PHONG_BUILD_FUZZERS needs clang's libFuzzer: configure with "
                        "-DCMAKE_CXX_COMPILER=clang++-14 (scripts/fuzz.sh does)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fsanitize=float-cast-overflow,float-divide-by-zero
                      -fno-omit-frame-pointer -D_GLIBCXX_ASSERTIONS)
  add_link_options(-fsanitize=address,undefined)
endif()
