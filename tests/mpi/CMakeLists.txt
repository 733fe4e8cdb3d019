# np = 1 against np = 2 for the continuum solvers (issue #10 "Reliability" item 2; docs/parallel.md):
# serial, then decomposePar + mpirun -np 2 <solver> -parallel + reconstructPar for three decompositions,
# every field compared at 5 written times (run_mpi.py, case from mpicase.py).
if(NOT DENSEBED_HAVE_OPENFOAM)
  return()
endif()
# denseTfmFoam: 500 steps of 1e-4 s; denseMfmFoam: 1000 steps (its jet cavity forms later). Tolerance 1e-7
# (1e-8 before the face-momentum ddtCorr, which lets this jet case grow round-off faster: docs/parallel.md)
# of each field's largest value (measured up to 2.6e-10; before the fixes 1e-4 to 1e-2).
set(_steps_denseTfmFoam 500)
set(_steps_denseMfmFoam 1000)
foreach(_s denseTfmFoam denseMfmFoam)
  add_test(NAME ${_s}.mpi.serialMatchesTwoRanks
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_mpi.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${_s}
                   ${_steps_${_s}} 1e-7)
  set_tests_properties(${_s}.mpi.serialMatchesTwoRanks PROPERTIES LABELS "foam;mpi"
                       ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1" RUN_SERIAL TRUE
                       PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 1500)
endforeach()
