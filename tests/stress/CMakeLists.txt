# Numerical-stability stress tests (issue #9 §3), ctest label 'stress': one test per row of the table in
# run_stress.py (stress.<case>); the whole table, with docs/stability.md updated, is
#   tests/stress/run_stress.py build/bin --update-doc docs/stability.md
# Each row: the solver survives with bounded fields, or stops with a message naming cause and remedy;
# rows of known solver defects print "known defect" and pass until the defect is fixed (then XPASS: FAIL).
if(NOT DENSEBED_HAVE_OPENFOAM)
  return()
endif()
execute_process(COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_stress.py - --list
                OUTPUT_VARIABLE _stress_cases RESULT_VARIABLE _stress_rc
                ERROR_VARIABLE _stress_err OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT _stress_rc EQUAL 0)
  message(FATAL_ERROR "tests/stress/run_stress.py --list failed: ${_stress_err}")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/run_stress.py)
string(REPLACE "\n" ";" _stress_cases "${_stress_cases}")
foreach(_c IN LISTS _stress_cases)
  add_test(NAME stress.${_c}
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_stress.py ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} --only ${_c})
  # Each solver run has its own wall-time bound in run_stress.py (60 s); 180 s covers mesh and checks.
  set_tests_properties(stress.${_c} PROPERTIES LABELS "stress" TIMEOUT 180 RUN_SERIAL TRUE
                       ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1"
                       PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL")
endforeach()
