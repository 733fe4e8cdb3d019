#!/usr/bin/env bash
# Prepares the OpenFOAM v1912 headers (lnInclude) and wmake tools from Debian's own source package
# (platform.md §2a), in DEST (git-ignored). Debian's libopenfoam ships binaries only.
# Usage: setup-openfoam-dev.sh DEST
set -euo pipefail
dest=${1:?usage: setup-openfoam-dev.sh DEST}
marker="$dest/.complete"
[ -f "$marker" ] && exit 0

if [ "$(id -u)" -ne 0 ] && ! grep -rqs '^Types: deb-src' /etc/apt/sources.list.d/ && ! grep -qs '^deb-src' /etc/apt/sources.list; then
  echo "denseBed: the OpenFOAM headers need Debian's source package: as root add a deb-src entry and run ./Allwmake again" >&2
  exit 1
fi

# A deb-src entry derived from the machine's own binary entry (same mirror, suites and key).
if ! grep -rqs '^Types: deb-src' /etc/apt/sources.list.d/ && ! grep -qs '^deb-src' /etc/apt/sources.list; then
  if [ -f /etc/apt/sources.list.d/debian.sources ]; then
    sed 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources > /etc/apt/sources.list.d/debian-src.sources
  else
    sed -n 's/^deb /deb-src /p' /etc/apt/sources.list > /etc/apt/sources.list.d/debian-src.list
  fi
  apt-get update -q
fi

echo "denseBed: preparing the OpenFOAM v1912 dev overlay in $dest (about a minute, once)"
rm -rf "$dest"; mkdir -p "$dest"; cd "$dest"
apt-get source --download-only openfoam >/dev/null
dsc=$(ls openfoam_*.dsc | head -1)
dpkg-source -x "$dsc" openfoam-src >/dev/null
rm -f openfoam_*.tar.* "$dsc"
rm -rf openfoam-src/tutorials            # 144 MB we do not need
cd openfoam-src
export USER=${USER:-root}
set +eu
. ./etc/bashrc WM_MPLIB=SYSTEMOPENMPI WM_LABEL_SIZE=32 WM_PRECISION_OPTION=DP WM_COMPILE_OPTION=Opt
set -eu
( cd wmake/src && ./Allmake >/dev/null )
( cd src && wmakeLnIncludeAll -j2 . >/dev/null
  cd TurbulenceModels && wmakeLnInclude -u phaseCompressible >/dev/null && wmakeLnInclude -u phaseIncompressible >/dev/null )
( cd applications/solvers/multiphase && for d in twoPhaseEulerFoam multiphaseEulerFoam reactingEulerFoam; do (cd $d && wmakeLnIncludeAll . >/dev/null); done )
touch "$marker"
echo "denseBed: OpenFOAM dev overlay ready"
