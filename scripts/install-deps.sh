#!/usr/bin/env bash
# Installs every Debian 12 package myodyn needs to build, test and run its studies.
# Idempotent: apt-get update/install run only when a package is missing. Works as root or via sudo.
set -euo pipefail

packages=(
  build-essential cmake g++            # C++20 toolchain, CMake >= 3.25
  libeigen3-dev                        # small fixed-size tensors, symmetric eigen-solves
  libcli11-dev                         # command line
  libfmt-dev                           # formatting
  nlohmann-json3-dev                   # summary.json
  zlib1g-dev                           # VTU compression
  libgmsh-dev                          # tetrahedral meshing of muscle geometry (Gmsh C++ API)
  libgtest-dev libgmock-dev            # unit and verification tests
  libbenchmark-dev                     # bench/
  gnuplot-nox                          # plots
  python3 python3-meshio               # independent VTU reader in tests
  clang libclang-rt-14-dev             # libFuzzer + sanitizers for the deck-reader fuzz test
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then sudo=""; else sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
