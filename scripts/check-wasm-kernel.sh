#!/usr/bin/env bash
# Compiles the lighting module's kernel for WebAssembly SIMD (em++ -msimd128, one static 4-lane
# target, no run-time dispatch) and runs a check under node: evaluate_lighting_batch must give
# the same bits as evaluate_lighting; then that the rasterizer's coverage kernels convert their
# depth in vectors. Needs Debian's emscripten (and its node) and llvm-objdump.
set -euo pipefail
cd "$(dirname "$0")/.."
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
src=src/lighting
export NODE_PATH=/usr/share/nodejs  # emscripten's own JavaScript tools need it too
em++ -O2 -msimd128 -std=c++20 -fno-math-errno -ffp-contract=off -Wall -Wextra -Werror -Iinclude \
  -DPHONG_SIMD_DISPATCH=0 -DPHONG_SIMD_TARGET=native -DPHONG_SIMD_LANES=4 \
  "$src/wasm_batch_check.cpp" "$src/shade_points.cpp" "$src/kernel.cpp" "$src/batch.cpp" \
  "$src/evaluate.cpp" "$src/light.cpp" -sSINGLE_FILE=1 -o "$out/check.js"
node "$out/check.js"

# The rasterizer's coverage kernels, compiled as the web build compiles them: their depth (4
# doubles a group, rounded to floats) must use WebAssembly's two-lane conversion
# (stage_lanes.hpp's convert), not one lane at a time (extract, demote, replace: LLVM 14's
# lowering of __builtin_convertvector), which made the kernel about a fifth slower.
em++ -O3 -msimd128 -std=c++20 -fno-math-errno -ffp-contract=off -fno-exceptions -Wall -Wextra \
  -Werror -Iinclude -include web/compat/charconv_float.hpp -DPHONG_SIMD_TARGET=native \
  -DPHONG_SIMD_LANES=4 -c src/raster/lane_kernels.cpp -o "$out/lane_kernels.o"
llvm-objdump -d "$out/lane_kernels.o" | llvm-cxxfilt | awk '
  /^[0-9a-f]+ <.*>:$/ { kernel = $0 ~ /::cover(_and_color)?\(/ ? $0 : ""; if (kernel) kernels++ }
  kernel && /f32x4.demote_zero_f64x2/ { vector[kernel]++ }
  kernel && /f32\.demote_f64/ && !seen[kernel]++ { print "lane by lane: " kernel; bad = 1 }
  END {
    for (k in vector) found++
    if (kernels != 2 || found != 2) { print "expected cover and cover_and_color with f32x4.demote_zero_f64x2, found " found " of " kernels; bad = 1 }
    if (bad) exit 1
    print "coverage kernels: the depth rounded two lanes at a time (f32x4.demote_zero_f64x2)"
  }'
