#!/usr/bin/env bash
# Install what sdgfrac needs to build, test and report, from Debian packages.
# Idempotent: installs only the packages that are missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libgsl-dev libhdf5-dev hdf5-tools
  libopenmpi-dev openmpi-bin
  libsqlite3-dev sqlite3
  libtomlplusplus-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-numpy python3-matplotlib python3-h5py
  libasan8 libubsan1  # the sanitizer build of scripts/ci_checks.sh (come with g++ 12)
  clang-tidy clang-format  # scripts/tidy.sh (CI) and scripts/format.sh
)
if [ "${SDGFRAC_WITH_BROWSER:-0}" = 1 ]; then
  packages+=(chromium)
fi
# ParaView's pvpython, for the test that opens field snapshots with its XDMF
# readers (tests/cli/simulate_fields.sh): about 130 packages, 0.5 GB, one
# minute to install (December 2026).
if [ "${SDGFRAC_WITH_PARAVIEW:-0}" = 1 ]; then
  packages+=(paraview python3-paraview)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
