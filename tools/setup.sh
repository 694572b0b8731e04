#!/usr/bin/env bash
# relsph set-up: installs the Debian packages the build needs (only those missing),
# then configures and builds the Release tree in build/release.
# Usage: tools/setup.sh [extra cmake configure arguments]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

packages=(
  cmake g++ make git
  libeigen3-dev libgsl-dev libhdf5-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev
  googletest libgtest-dev libbenchmark-dev
  python3-matplotlib python3-numpy python3-h5py
  python3-dev pybind11-dev python3-pybind11 python3-pytest
)
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing missing Debian packages: ${missing[*]}"
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake --preset release "$@" >/dev/null
cmake --build --preset release -j "$(nproc)"
