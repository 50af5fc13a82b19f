#!/usr/bin/env bash
# The README's second set-up command: install, build, run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh -DPHONG_WARNINGS_AS_ERRORS=ON
ctest --test-dir build --output-on-failure --parallel "$(nproc)"
# Hardening (docs/reliability.md): every test again under ASan + UBSan, the threaded tests under
# TSan, and each fuzz target for 30 s so a loader regression fails CI.
./scripts/sanitize.sh
./scripts/tsan.sh
./scripts/fuzz.sh 30
