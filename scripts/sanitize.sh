#!/usr/bin/env bash
# Builds phong with AddressSanitizer and UndefinedBehaviorSanitizer (float-cast-overflow and
# float-divide-by-zero included, stopping at the first report) into build-asan/ and runs every
# test there. Slower than scripts/test.sh; run it before changing the raster core or a loader.
# PHONG_JOBS sets the build (and test) job count; default: every core.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fsanitize=float-cast-overflow,float-divide-by-zero"
# Debug at -O1: assertions on (no NDEBUG), the one build of CI that checks them, and optimised
# less than -O2, as the sanitized build is CI's longest step (docs/reliability.md). The SIMD
# kernels beyond the baseline are -O2 in every build (cmake/warnings.cmake).
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
  -DPHONG_BUILD_BENCHMARKS=OFF -DPHONG_BUILD_PYTHON=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build build-asan --parallel "${PHONG_JOBS:-$(nproc)}"
# The Python module is left out: an instrumented extension needs the ASan runtime preloaded
# into the interpreter; its tests run in the Release build.
# OSMesa's own allocations outlive the process by design; leaks are not what this run checks.
ASAN_OPTIONS=detect_leaks=0 ctest --test-dir build-asan --output-on-failure --parallel "${PHONG_JOBS:-$(nproc)}"
