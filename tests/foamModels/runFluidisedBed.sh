#!/bin/bash
# Debian's twoPhaseEulerFoam fluidisedBed tutorial with denseBed's models loaded from
# libdenseFoamModels (docs/foam-models.md). Prints PASS on success (ctest PASS_REGULAR_EXPRESSION).
#
#   runFluidisedBed.sh MODE LIB WORKDIR
#     drag          laminar/fluidisedBed, drag denseBed::ErgunWenYu, 50 steps
#     kineticTheory RAS/fluidisedBed (kineticTheory, equilibrium off) with the drag and
#                   every kinetic-theory sub-model replaced by denseBed's, 50 steps
#     unknownDrag   laminar/fluidisedBed, drag denseBed::NoSuchLaw: must fail listing the
#                   valid names, ours included
#     badLibs       laminar/fluidisedBed, drag denseBed::ErgunWenYu, libs entry misspelt: the
#                   "Could not load" warning and then the unknown-name error reach the log
#     prepare       laminar/fluidisedBed as shipped (stock drag), blockMesh + setFields only:
#                   the case foamModelsParityTests reads
set -u
mode=$1 lib=$2 work=$3
examples=/usr/share/doc/openfoam-examples/examples/multiphase/twoPhaseEulerFoam
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
fail() { echo "FAIL ($mode): $*"; exit 1; }

case $mode in
  drag|unknownDrag|badLibs|prepare) tutorial=$examples/laminar/fluidisedBed ;;
  kineticTheory) tutorial=$examples/RAS/fluidisedBed ;;
  *) fail "unknown mode" ;;
esac
[ -f "$lib" ] || fail "no library $lib"

rm -rf "$work" && mkdir -p "$work" && cp -r "$tutorial"/. "$work"/ && cd "$work" || fail "cannot copy $tutorial"
find . -name '*.gz' -exec gunzip -f {} +
# What the tutorial's Allrun does: restore0Dir, blockMesh, setFields.
for f in 0/*.orig; do cp "$f" "${f%.orig}"; done

# 50 steps of the tutorial's 2e-4 s, and our library.
sed -i -e 's/^endTime .*/endTime         0.01;/' -e 's/^writeInterval .*/writeInterval   0.01;/' system/controlDict
case $mode in
  prepare) ;;
  badLibs) printf '\nlibs ("%s");\n' "${lib%.so}Misspelt.so" >> system/controlDict ;;
  *) printf '\nlibs ("%s");\n' "$lib" >> system/controlDict ;;
esac

case $mode in
  drag|kineticTheory|badLibs) dragType=denseBed::ErgunWenYu ;;
  unknownDrag) dragType=denseBed::NoSuchLaw ;;
  prepare) dragType=GidaspowErgunWenYu ;;
esac
[ $mode = prepare ] || sed -i "s/type *GidaspowErgunWenYu;/type            $dragType;/" constant/phaseProperties
grep -q "type *$dragType;" constant/phaseProperties || fail "drag entry not replaced"

if [ "$mode" = kineticTheory ]; then
  # The thesis set (docs/foam-models.md): Ma-Ahmadi RDF with alphaMax 0.60, Nieuwland/Kuipers pressure,
  # viscosity and conductivity. Frictional stress stays the tutorial's (needed by its packing).
  sed -i -e 's/viscosityModel .*/viscosityModel          denseBed::Nieuwland;/' \
         -e 's/conductivityModel .*/conductivityModel       denseBed::Nieuwland;/' \
         -e 's/granularPressureModel .*/granularPressureModel   denseBed::Nieuwland;/' \
         -e 's/radialModel .*/radialModel             denseBed::MaAhmadi;/' \
         -e '0,/alphaMax .*/s//alphaMax                0.60;/' \
         constant/turbulenceProperties.particles
  [ "$(grep -c 'denseBed::' constant/turbulenceProperties.particles)" = 4 ] || fail "kinetic theory entries not replaced"
  grep -q 'alphaMax *0.60;' constant/turbulenceProperties.particles || fail "alphaMax not set to the thesis 0.60"
fi

blockMesh > log.blockMesh 2>&1 || fail "blockMesh (log.blockMesh)"
setFields > log.setFields 2>&1 || fail "setFields (log.setFields)"
if [ "$mode" = prepare ]; then echo "case ready in $work"; echo PASS; exit 0; fi
/usr/bin/twoPhaseEulerFoam > log.twoPhaseEulerFoam 2>&1
rc=$?
log=log.twoPhaseEulerFoam

if [ "$mode" = unknownDrag ]; then
  [ $rc -ne 0 ] || fail "twoPhaseEulerFoam accepted an unknown drag model"
  grep -q "Unknown dragModel type denseBed::NoSuchLaw" $log || fail "no 'Unknown dragModel type' message"
  grep -q "Valid dragModel types" $log || fail "no list of valid names"
  for name in ErgunWenYu Ergun WenYu ErgunModified Beetstra BeetstraPolydisperse \
              BeetstraPolydisperseCubic KochHill Foscolo Garside; do
    grep -qx " *denseBed::$name" $log || fail "denseBed::$name missing from the list of valid names"
  done
  grep -qx " *GidaspowErgunWenYu" $log || fail "stock names missing from the list"
  echo "unknown name rejected with the list of valid names"
  echo PASS
  exit 0
fi

if [ "$mode" = badLibs ]; then
  [ $rc -ne 0 ] || fail "twoPhaseEulerFoam ran without the library"
  grep -q "Could not load" $log || fail "no 'Could not load' warning"
  grep -q "Unknown dragModel type denseBed::ErgunWenYu" $log || fail "no 'Unknown dragModel type' message"
  echo "misspelt libs entry: warning, then the unknown-name error"
  echo PASS
  exit 0
fi

[ $rc -eq 0 ] || { tail -30 $log; fail "twoPhaseEulerFoam exited with $rc"; }
grep -q "Selecting dragModel for (particles in air): denseBed::ErgunWenYu" $log || fail "drag model not selected"
if [ "$mode" = kineticTheory ]; then
  grep -q "Selecting radialModel denseBed::MaAhmadi" $log || fail "radialModel not selected"
  grep -q "Selecting viscosityModel denseBed::Nieuwland" $log || fail "viscosityModel not selected"
  grep -q "Selecting conductivityModel denseBed::Nieuwland" $log || fail "conductivityModel not selected"
  grep -q "Selecting granularPressureModel denseBed::Nieuwland" $log || fail "granularPressureModel not selected"
fi
grep -q "^Time = 0.01$" $log || fail "did not reach t = 0.01"
tail -5 $log | grep -q "^End" || fail "no End"
grep -qi "nan" $log && fail "NaN in the log"
grep "ExecutionTime" $log | tail -1
grep -E "values limited" $log
echo PASS
