#!/usr/bin/env bash
# Installs every Debian 12 (bookworm) package isoskin needs to build, test and run.
# Skips packages that are already installed; works as root or through sudo.
# Usage: packaging/install-deps.sh [--runtime-only]
set -euo pipefail

build_pkgs=(
  build-essential cmake ninja-build ccache pkg-config git
  libglm-dev libeigen3-dev libtbb-dev libassimp-dev libopenmesh-dev
  libopenvdb-dev libboost-iostreams-dev libopenvdb-tools
  nlohmann-json3-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
  qtbase5-dev libqt5opengl5-dev libvtk9-dev libvtk9-qt-dev
  clang-format python3
  clang-14 libfuzzer-14-dev libclang-rt-14-dev
)
# nodejs and npm run the Khronos glTF-Validator in the tests (npm installs it into the build
# tree). A nodejs from elsewhere (NodeSource) brings its own npm and conflicts with Debian's:
# then neither is asked for.
if ! command -v npm >/dev/null 2>&1; then build_pkgs+=(nodejs npm); fi
runtime_pkgs=(xvfb xauth libgl1-mesa-dri mesa-utils-bin)

pkgs=("${build_pkgs[@]}" "${runtime_pkgs[@]}")
if [ "${1:-}" = "--runtime-only" ]; then pkgs=("${runtime_pkgs[@]}"); fi

missing=()
for p in "${pkgs[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "isoskin: all ${#pkgs[@]} Debian packages are already installed."
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "isoskin: need root or sudo to install: ${missing[*]}" >&2
    exit 1
  fi
fi

echo "isoskin: installing ${#missing[@]} Debian packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
