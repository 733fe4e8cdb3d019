# Sourced by the run_*.sh case tests after setting $bin (the build's bin directory): what Debian's
# OpenFOAM and Open MPI need, the case templates' directory ($here), and a scratch directory ($work)
# removed on exit.
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
export WM_PROJECT_DIR=/usr/share/openfoam
export LD_LIBRARY_PATH="$bin/../lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work=$(mktemp -d)
[ -n "${KEEP_CASE:-}" ] || trap 'rm -rf "$work"' EXIT
