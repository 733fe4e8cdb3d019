# Smoke runs of the tutorials (issue 8: "CI runs only smoke versions, a few flow steps of each tutorial"):
# each tutorial's own `Allrun --smoke`, in place (run/ and results/smoke/ are git-ignored).
if(NOT DENSEBED_HAVE_OPENFOAM)
  return()
endif()
set(_tut ${PROJECT_SOURCE_DIR}/tutorials)
foreach(_t ch6-umf ch2-mfm-binary)
  add_test(NAME tutorial.${_t}.smoke COMMAND ${_tut}/${_t}/Allrun --smoke)
  set_tests_properties(tutorial.${_t}.smoke PROPERTIES LABELS "tutorial;foam" TIMEOUT 600 RUN_SERIAL TRUE)
endforeach()
# The pseudo-bidisperse pipeline (two identical MFM species, one MFM species, denseTfmFoam): PASS when the
# three agree at start-up (0.02 s) to 1e-3 in bed height and pressure drop (measured: 4e-4).
add_test(NAME tutorial.ch2-mfm-binary.pseudoBidisperse.smoke COMMAND ${_tut}/ch2-mfm-binary/Allrun --smoke --sweep pseudoBidisperse)
set_tests_properties(tutorial.ch2-mfm-binary.pseudoBidisperse.smoke PROPERTIES LABELS "tutorial;foam;mfm" TIMEOUT 600 RUN_SERIAL TRUE
                     PASS_REGULAR_EXPRESSION "check: .*PASS" FAIL_REGULAR_EXPRESSION "FAIL")
# ch4-bubble-dem prints PASS or FAIL for its smoke pipeline.
add_test(NAME tutorial.ch4-bubble-dem.smoke COMMAND ${_tut}/ch4-bubble-dem/Allrun --smoke)
set_tests_properties(tutorial.ch4-bubble-dem.smoke PROPERTIES LABELS "tutorial;foam" TIMEOUT 600 RUN_SERIAL TRUE
                     PASS_REGULAR_EXPRESSION "smoke\\): PASS" FAIL_REGULAR_EXPRESSION "FAIL")
# ch4-bubble-tfm prints PASS or FAIL for its smoke pipeline.
add_test(NAME tutorial.ch4-bubble-tfm.smoke COMMAND ${_tut}/ch4-bubble-tfm/Allrun --smoke)
set_tests_properties(tutorial.ch4-bubble-tfm.smoke PROPERTIES LABELS "tutorial;foam" TIMEOUT 600 RUN_SERIAL TRUE
                     PASS_REGULAR_EXPRESSION "smoke\\): PASS" FAIL_REGULAR_EXPRESSION "FAIL")
# ch2-equipartition, ch3-dia-verification and ch5-segregation-dem print PASS or FAIL for their smoke
# pipelines (< 60 s each).
foreach(_t ch2-equipartition ch3-dia-verification ch5-segregation-dem)
  add_test(NAME tutorial.${_t}.smoke COMMAND ${_tut}/${_t}/Allrun --smoke)
  set_tests_properties(tutorial.${_t}.smoke PROPERTIES LABELS "tutorial;foam" TIMEOUT 600 RUN_SERIAL TRUE
                       PASS_REGULAR_EXPRESSION "smoke\\): PASS" FAIL_REGULAR_EXPRESSION "FAIL")
endforeach()
