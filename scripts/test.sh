#!/usr/bin/env bash
# The README's second set-up command: install, build, run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh -DPHONG_WARNINGS_AS_ERRORS=ON
ctest --test-dir build --output-on-failure --parallel "$(nproc)"
