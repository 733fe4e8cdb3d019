#!/usr/bin/env bash
# Installs the Debian 12 packages denseBed needs (as root), or names them and stops (not root).
set -euo pipefail

packages=(
  # OpenFOAM v1912 and LIGGGHTS 3.8.0 as Debian ships them (platform.md §1)
  openfoam libopenfoam openfoam-examples liggghts libliggghts-dev liggghts-doc
  # MPI headers and launcher (libliggghts-dev does not pull mpi.h in)
  libopenmpi-dev openmpi-bin mpi-default-dev
  # numerics, I/O, tests, benchmarks, build
  libeigen3-dev libhdf5-dev libgtest-dev libgmock-dev libbenchmark-dev
  # GNU time: wall and CPU seconds of whole runs in the bench/ scripts
  time
  # image I/O of the analysis toolkit's DIA (libpng + libjpeg; libopencv-dev would pull ~170 packages)
  libpng-dev libjpeg-dev
  # PNG plots of the tutorials and the analysis CLI (python3 + matplotlib, driven by tools/plot)
  python3 python3-matplotlib
  cmake g++ make dpkg-dev ca-certificates
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -ne 0 ]; then
  echo "denseBed: missing Debian packages: ${missing[*]} -- install them with: sudo apt-get install --no-install-recommends ${missing[*]}" >&2
  exit 1
fi

echo "denseBed: installing ${#missing[@]} Debian packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
