#!/usr/bin/env bash
# Install what FloeSPH needs on Debian 12 (only the missing packages), then configure and build.
# Usage: scripts/setup.sh [PRESET]   (PRESET: release (default), ci, debug)
set -euo pipefail
preset="${1:-release}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"

packages=(g++ cmake make libeigen3-dev libboost-program-options-dev libhdf5-dev
          libgtest-dev libbenchmark-dev python3 python3-numpy python3-scipy python3-matplotlib
          python3-h5py)
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake --preset "$preset" > /dev/null
cmake --build --preset "$preset" -j "$(nproc)"
