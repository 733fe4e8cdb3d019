# The rank-to-rank particle <-> cell map of denseDemFoam's coupling core (tests/cfdDem/DistributedMapMpi.cpp;
# needs no OpenFOAM): volume conservation and agreement with the serial map, on 1, 2 and 3 ranks (3
# oversubscribed on 2 cores).
add_executable(cfdDemMpiTests ${CMAKE_SOURCE_DIR}/tests/cfdDem/DistributedMapMpi.cpp)
target_link_libraries(cfdDemMpiTests PRIVATE denseBed::cfdDem GTest::gmock GTest::gtest)
find_program(DENSEBED_MPIRUN mpirun REQUIRED)
foreach(_np 1 2 3)
  add_test(NAME cfdDem.mpi.distributedMap.np${_np}
           COMMAND ${DENSEBED_MPIRUN} -np ${_np} --oversubscribe $<TARGET_FILE:cfdDemMpiTests>)
  set_tests_properties(cfdDem.mpi.distributedMap.np${_np} PROPERTIES LABELS "cfdDem;mpi;dem"
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_mpi_yield_when_idle=1"
                       TIMEOUT 120)
endforeach()

if(NOT DENSEBED_HAVE_OPENFOAM)
  return()
endif()
# np = 1 against np = 2 for the continuum solvers (issue #10 "Reliability" item 2; docs/parallel.md):
# serial, then decomposePar + mpirun -np 2 <solver> -parallel + reconstructPar for three decompositions,
# every field compared at 5 written times (run_mpi.py, case from mpicase.py).
# denseTfmFoam: 500 steps of 1e-4 s; denseMfmFoam: 1000 steps (its jet cavity forms later). Tolerance 1e-7
# (1e-8 before the face-momentum ddtCorr, which lets this jet case grow round-off faster: docs/parallel.md)
# of each field's largest value (measured up to 2.6e-10; before the fixes 1e-4 to 1e-2).
set(_steps_denseTfmFoam 500)
set(_steps_denseMfmFoam 1000)
# denseTfmFoam 3e-6 since the MULES step is bounded about the mixture flux (13 December 2026): measured up to 1.1e-6
# (diagonal cut), and a serial run with the p tolerance at 1e-12 already differs from the default by 2.6e-7,
# so this jet case amplifies solver-tolerance differences to that level within 500 steps (docs/parallel.md).
set(_tol_denseTfmFoam 3e-6)
set(_tol_denseMfmFoam 1e-7)
foreach(_s denseTfmFoam denseMfmFoam)
  add_test(NAME ${_s}.mpi.serialMatchesTwoRanks
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_mpi.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${_s}
                   ${_steps_${_s}} ${_tol_${_s}})
  set_tests_properties(${_s}.mpi.serialMatchesTwoRanks PROPERTIES LABELS "foam;mpi"
                       ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1" RUN_SERIAL TRUE
                       PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 1500)
endforeach()

# denseDemFoam: np = 1 against np = 2, gas and particle decompositions that do not match, a parallel restart,
# the divided and the diffused kernel (run_mpi_dem.py states the horizon, 0.02 s, and the tolerances).
add_test(NAME denseDemFoam.mpi.serialMatchesTwoRanks
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_mpi_dem.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} 0.02)
set_tests_properties(denseDemFoam.mpi.serialMatchesTwoRanks PROPERTIES LABELS "foam;mpi;dem"
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1" RUN_SERIAL TRUE
                     PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 1500)

