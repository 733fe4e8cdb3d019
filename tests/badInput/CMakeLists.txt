# Issue #10 "Reliability": the bad-input table (cases.tsv, run_bad_input.py; docs/stability.md "Bad input")
# and the kill-during-output test. The table runs every tool as a user would; without OpenFOAM its
# denseDemFoam and denseTfmFoam rows are skipped (and the kill test, a denseDemFoam run, is not added).
set(_d ${CMAKE_CURRENT_SOURCE_DIR})
set(_bin ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
if(DENSEBED_HAVE_OPENFOAM)
  add_test(NAME badInput.table COMMAND ${_d}/run_bad_input.py ${_bin})
  set_tests_properties(badInput.table PROPERTIES LABELS "badInput;foam;cfdDem;tfm;mfm;liggghts;cli"
                       PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 900)
else()
  add_test(NAME badInput.table COMMAND ${_d}/run_bad_input.py ${_bin}
           --skip-tools denseDemFoam,denseTfmFoam,denseMfmFoam)
  set_tests_properties(badInput.table PROPERTIES LABELS "badInput;liggghts;cli"
                       PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 300)
endif()
if(NOT DENSEBED_HAVE_OPENFOAM)
  return()
endif()
add_test(NAME badInput.killDuringWrite COMMAND ${_d}/run_kill_during_write.sh ${_bin})
set_tests_properties(badInput.killDuringWrite PROPERTIES LABELS "badInput;foam;cfdDem"
                     PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 600 RUN_SERIAL TRUE)
