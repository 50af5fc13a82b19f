#!/usr/bin/env bash
# The README's second set-up command: install, build, run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh -DPHONG_WARNINGS_AS_ERRORS=ON
ctest --test-dir build --output-on-failure --parallel "$(nproc)"
# The Phong lab in headless Chromium (docs/web.md): the WebAssembly build, then the browser tests
# against the command line just built; screenshots in build/web-test/.
./scripts/build-web.sh
/usr/bin/python3 tests/web/test_page.py --build-web build-web --phong build/apps/phong/phong --out build/web-test
# Hardening (docs/reliability.md, which gives the time each adds): every test again with
# assertions on under ASan + UBSan, the raster and image tests (the threaded ones) under TSan,
# each fuzz target for 15 s.
./scripts/sanitize.sh
./scripts/tsan.sh
./scripts/fuzz.sh 15
