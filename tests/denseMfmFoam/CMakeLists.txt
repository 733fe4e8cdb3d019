# denseMfmFoam cases (issue 6 tests): run as a user would, results checked by check_mfm.py (docs/mfm.md).
if(NOT DENSEBED_HAVE_OPENFOAM)
  return()
endif()
foreach(_t conservation identical tfm maxPacking restart traceSpecies staticSegregation diluteViscousShare)
  add_test(NAME denseMfmFoam.${_t}
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_mfm.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${_t})
  set_tests_properties(denseMfmFoam.${_t} PROPERTIES LABELS "foam;mfm;solver"
                       ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1"
                       PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL" TIMEOUT 300)
endforeach()
