#!/usr/bin/env bash
# Rewrites the golden images from the current build. Run after an intended change to the
# renderer, then open the images and check them before committing.
set -euo pipefail
cd "$(dirname "$0")/.."
./build/apps/phong/phong render -q -o tests/golden/builtin_320x180.png --size 320x180
echo "wrote tests/golden/builtin_320x180.png: look at it before committing"
