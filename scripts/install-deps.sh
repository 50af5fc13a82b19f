#!/usr/bin/env bash
# Installs everything phong needs to build, test and benchmark, from Debian 12 packages only.
# Used by the README's set-up commands and by .ci/run, so a fresh machine and CI agree.
set -euo pipefail

packages=(
  build-essential cmake ninja-build
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev
  libpng-dev libjpeg62-turbo-dev libopenexr-dev libosmesa6-dev
  libdeflate-dev zlib1g-dev
  glmark2-data assimp-testmodels povray-examples
  libassimp-dev
  libfreetype-dev fonts-dejavu-core
  clang-14 libclang-rt-14-dev llvm-14 clang-format-14
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib python3-distributed
  python3-pip python3-venv python3-setuptools python3-wheel python3-build
  openimageio-tools hyperfine
  emscripten chromium chromium-driver python3-selenium
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
