#!/usr/bin/env bash
# The README's first set-up command: install, build, and run the main job on the built-in scene.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
./build/apps/phong/phong render -o phong-default.png
