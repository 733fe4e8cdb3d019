# denseDemFoam cases (issue "CFD-DEM" tests 1 and 2): run as a user would, results checked by the scripts.
if(NOT DENSEBED_HAVE_OPENFOAM)
  return()
endif()
add_test(NAME denseDemFoam.singleParticleSettling
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_settling.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
add_test(NAME denseDemFoam.packedBedErgun
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_packed_bed.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} 0.2 0.5 1.0)
# Binary packed bed: the polydisperse drag gets the local Sauter mean (run_packed_bed_binary.sh).
add_test(NAME denseDemFoam.packedBedBinarySauter
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_packed_bed_binary.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} --against-plain 0.2)
add_test(NAME denseDemFoam.packedBedBinaryBeetstra
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_packed_bed_binary.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} BeetstraPolydisperse 0.2 1.0)
# The thesis' ideal gas (equationOfState idealGas): packed bed at 5000 Pa, rho_g up 19% across the bed.
add_test(NAME denseDemFoam.packedBedIdealGas
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_packed_bed_ideal_gas.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} 8 5000)
set_tests_properties(denseDemFoam.singleParticleSettling denseDemFoam.packedBedErgun denseDemFoam.packedBedIdealGas
                     denseDemFoam.packedBedBinarySauter denseDemFoam.packedBedBinaryBeetstra PROPERTIES
                     LABELS "foam;cfdDem;solver" PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL"
                     TIMEOUT 300)
add_test(NAME denseDemFoam.badInputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_bad_inputs.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(denseDemFoam.badInputs PROPERTIES LABELS "foam;cfdDem;badInput"
                     PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 600)
add_test(NAME denseDemFoam.umfRamp COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_umf_ramp.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(denseDemFoam.umfRamp PROPERTIES LABELS "foam;cfdDem;solver;long"
                     PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 900)
add_test(NAME denseDemFoam.restart COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_restart.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
add_test(NAME denseDemFoam.restartConservative
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_restart.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} conservative)
add_test(NAME denseDemFoam.restartIdealGas
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_restart.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} idealGas)
# demSetup minimal (forces only before each sub-cycle) against full (LIGGGHTS set up again): run_dem_setup.sh.
add_test(NAME denseDemFoam.demSetupMinimalMatchesFull
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_dem_setup.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
# Gas mass of the ideal gas in a bubbling bed: dM = dt (in - out) every flow step (run_ideal_gas_mass.sh).
add_test(NAME denseDemFoam.idealGasMass
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_ideal_gas_mass.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
# Cell-by-cell gas continuity with falling particles: d(eps)/dt + div(eps_f phi) = 0 (run_falling_slab.sh).
add_test(NAME denseDemFoam.fallingSlabContinuity
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_falling_slab.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(denseDemFoam.restart denseDemFoam.restartConservative denseDemFoam.restartIdealGas
                     denseDemFoam.demSetupMinimalMatchesFull denseDemFoam.idealGasMass denseDemFoam.fallingSlabContinuity PROPERTIES LABELS "foam;cfdDem;solver"
                     PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 600)
# Momentum exchange (issue #4 Deliver 2): conservative |P - G_prev|/|G_prev| <= 1e-12 every flow step, the
# semi-implicit mismatch reported and larger, the K dt_flow/m >= 1 fallback named (run_momentum_exchange.sh).
add_test(NAME denseDemFoam.momentumExchange
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_momentum_exchange.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
set_tests_properties(denseDemFoam.momentumExchange PROPERTIES LABELS "foam;cfdDem;solver"
                     PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 300)
