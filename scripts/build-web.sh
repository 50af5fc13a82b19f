#!/usr/bin/env bash
# Builds the Phong lab (docs/web.md) with Debian's emscripten: the library's own CMake targets
# compiled to WebAssembly, the page and its module in build-web/ (CMake's files in
# build-web/cmake/). Leaves out what a browser cannot have: the command line, tests,
# benchmarks, PNG/EXR files, the OSMesa reference.
set -euo pipefail
cd "$(dirname "$0")/.."
# Debian's emscripten finds its node modules here, and works offline with its frozen cache.
export NODE_PATH=${NODE_PATH:-/usr/share/nodejs}
out="$PWD/build-web"
emcmake cmake -S . -B build-web/cmake -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS="-fexceptions -msimd128" -DPHONG_SIMD_DISPATCH=OFF -DPHONG_SIMD_NATIVE_LANES=4 \
  -DPHONG_BUILD_WEB=ON -DPHONG_BUILD_APPS=OFF -DPHONG_BUILD_TESTS=OFF -DPHONG_BUILD_BENCHMARKS=OFF \
  -DPHONG_BUILD_GL_REFERENCE=OFF -DPHONG_IMAGE_CODECS=OFF -DPHONG_WEB_OUTPUT_DIR="$out" "$@"
cmake --build build-web/cmake --parallel "$(nproc)"
echo "build-web/index.html: serve it with  /usr/bin/python3 -m http.server -d build-web -b 127.0.0.1 8000"
