# Sourced by Allwmake, Allrun and Alltest: what the tools need at run time, set inside the project's own scripts.
# Open MPI refuses root unless told (CI runs as root); OpenFOAM binaries need only WM_PROJECT_DIR (platform.md §1, §5).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
export WM_PROJECT_DIR=/usr/share/openfoam
DENSEBED_ROOT=${DENSEBED_ROOT:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}
export DENSEBED_ROOT
export DENSEBED_BUILD=${DENSEBED_BUILD:-$DENSEBED_ROOT/build}
export PATH="$DENSEBED_BUILD/bin:$PATH"
export LD_LIBRARY_PATH="$DENSEBED_BUILD/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
