#!/usr/bin/env bash
# Installs the Debian 12 packages that building and testing Manipulator Studio needs.
# Runs apt-get only when something is missing; uses sudo when not root.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config
  # core libraries
  libeigen3-dev nlohmann-json3-dev libcli11-dev libpagmo-dev libboost-dev
  # URDF export/import and symbolic models
  liburdfdom-dev libginac-dev
  # tests, oracles and benchmarks
  libgtest-dev libgmock-dev googletest libbenchmark-dev liborocos-kdl-dev
  libkdl-parser-dev liburdfdom-tools
  # fuzzing the file readers (libFuzzer)
  clang-14 libclang-rt-14-dev
  # desktop application: Qt 6, VTK 9 (without its Qt 5 module)
  qt6-base-dev libqt6opengl6-dev qt6-charts-dev qt6-tools-dev qt6-l10n-tools qt6-tools-dev-tools
  qt6-translations-l10n qt6-svg-dev libvtk9-dev
  # GUI tests and screenshots under a virtual X server
  xvfb xauth libgl1-mesa-dri
  # packaging checks (scripts/package.sh)
  dpkg-dev desktop-file-utils appstream groff-base
  # design campaigns on a real single-node Slurm (tests/slurm/)
  slurm-wlm munge
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages are installed"
  exit 0
fi

sudo=()
[ "$(id -u)" -eq 0 ] || sudo=(sudo)
echo "install-deps: installing ${missing[*]}"
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
"${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
