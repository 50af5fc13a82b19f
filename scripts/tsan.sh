#!/usr/bin/env bash
# Builds the raster tests with ThreadSanitizer into build-tsan/ and runs them all, the threaded
# ones included (one image for thread counts 1, 2, 3 and 8 in every shading mode; a Renderer
# reused across frames and thread counts), then the image tests (the PNG and EXR encoders
# compress bands and chunks on several threads). Any data race fails the run.
# PHONG_JOBS sets the build (and test) job count; default: every core.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPHONG_BUILD_BENCHMARKS=OFF -DPHONG_BUILD_PYTHON=OFF \
  -DCMAKE_CXX_FLAGS="-fsanitize=thread" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" > /dev/null
cmake --build build-tsan --target phong_raster_tests phong_image_tests --parallel "${PHONG_JOBS:-$(nproc)}"
# halt_on_error: a race is a failure, not a warning in a log nobody reads.
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" build-tsan/src/raster/phong_raster_tests
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" build-tsan/src/image/phong_image_tests
