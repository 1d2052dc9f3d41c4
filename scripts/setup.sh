#!/usr/bin/env bash
# Installs the Debian 12 packages frep needs (only those missing; sudo when not root),
# configures into build/ and builds everything. Binaries land in build/bin/.
# Usage: scripts/setup.sh        (from anywhere; it works in the repo root)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config
  libembree-dev libtbb-dev libglfw3-dev libimgui-dev libosmesa6-dev libegl1-mesa-dev libgl1-mesa-dri
  libopenexr-dev libopenimageio-dev openimageio-tools libglm-dev libgtest-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev clang-format python3-glad python3-matplotlib xvfb xauth
  python3-distributed python3-dask python3-tqdm python3-openimageio
  libpng-dev clang-15 libfuzzer-15-dev glslang-tools
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  # apt-get update first: libosmesa6 pulls the Mesa stack to the same point release.
  $sudo apt-get update -q
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${missing[@]}"
fi

cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DFREP_UNITY_BUILD=ON
cmake --build build
