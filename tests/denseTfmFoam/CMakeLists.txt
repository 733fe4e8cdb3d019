# denseTfmFoam cases (issue 5 tests): run as a user would, results checked by the scripts (docs/tfm.md).
if(NOT DENSEBED_HAVE_OPENFOAM)
  return()
endif()
set(_d ${CMAKE_CURRENT_SOURCE_DIR})
set(_bin ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
add_test(NAME denseTfmFoam.massConservation COMMAND ${_d}/run_conservation.sh ${_bin})
add_test(NAME denseTfmFoam.haffCooling COMMAND ${_d}/run_haff.sh ${_bin})
# U0 = 0.4 m/s < U_mf: gas pressure drop = Ergun, gas drop + solids stress = bed weight (2%).
add_test(NAME denseTfmFoam.belowUmfErgun COMMAND ${_d}/run_column.sh ${_bin} 0.4 1 ergun)
# Static bed at U = 0. DISABLED: the settled bed still creeps (1e-3 m/s at 2 s, decaying slowly),
# so rest and hydrostatics fail at 2 s; it passed at 4 s with an earlier build. docs/tfm.md "Left".
add_test(NAME denseTfmFoam.staticBed COMMAND ${_d}/run_column.sh ${_bin} 0 2 rest)
# (enabled in session 3: faceDdtCorr)
set_tests_properties(denseTfmFoam.massConservation denseTfmFoam.haffCooling denseTfmFoam.belowUmfErgun
                     denseTfmFoam.staticBed PROPERTIES
                     LABELS "foam;tfm;solver" PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL"
                     TIMEOUT 120)
# Restart to round-off: run to T, and to T/2 + restart to T (docs/stability.md).
add_test(NAME denseTfmFoam.restart COMMAND ${_d}/run_restart.sh ${_bin})
set_tests_properties(denseTfmFoam.restart PROPERTIES LABELS "foam;tfm;solver"
                     PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 300)
# Chapter-4 injection (orificeInletVelocity): inlet flux exact, one bubble of alpha.solids < 0.2.
add_test(NAME denseTfmFoam.injectionBubble COMMAND ${_d}/run_injection.sh ${_bin})
set_tests_properties(denseTfmFoam.injectionBubble PROPERTIES LABELS "foam;tfm;solver"
                     PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 120)
# Johnson-Jackson partial-slip solids walls: specularity 0 = slip bitwise, 0 < u_w/u_c < 1 otherwise.
add_test(NAME denseTfmFoam.johnsonJacksonWalls COMMAND ${_d}/run_jj_walls.sh ${_bin})
set_tests_properties(denseTfmFoam.johnsonJacksonWalls PROPERTIES LABELS "foam;tfm;solver"
                     PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 300)
# Kinetic-theory families and the Schaeffer frictional viscosity selected by name: bounded, named in the
# log, and each changes the solution.
add_test(NAME denseTfmFoam.closureFamilies COMMAND ${_d}/run_closure_families.sh ${_bin})
set_tests_properties(denseTfmFoam.closureFamilies PROPERTIES LABELS "foam;tfm;solver"
                     PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 400)
# Johnson-Jackson granular-energy walls: (0, e_w 1) = zeroGradient bitwise, dissipating walls below the cell
# value, producing walls above it.
add_test(NAME denseTfmFoam.johnsonJacksonTheta COMMAND ${_d}/run_jj_theta.sh ${_bin})
set_tests_properties(denseTfmFoam.johnsonJacksonTheta PROPERTIES LABELS "foam;tfm;solver"
                     PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 300)
