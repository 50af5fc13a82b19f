#!/usr/bin/env bash
# Compiles the lighting module's kernel for WebAssembly SIMD (em++ -msimd128, one static 4-lane
# target, no run-time dispatch) and runs a check under node: evaluate_lighting_batch must give
# the same bits as evaluate_lighting. Needs Debian's emscripten (and its node).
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
