# LIGGGHTS styles: GoogleTest against analytic collisions, and bad style lines run out of process.
file(GLOB_RECURSE liggghts_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
add_executable(liggghtsTests ${liggghts_tests})
target_include_directories(liggghtsTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(liggghtsTests PRIVATE denseBed::liggghtsStyles GTest::gmock GTest::gtest_main)
gtest_discover_tests(liggghtsTests PROPERTIES LABELS liggghts DISCOVERY_TIMEOUT 60)

# Each tests/liggghts/badInput/<name>.in starts with "# expect: <regex>" (style.md convention 8):
# LIGGGHTS' error->all exits, so the message is checked on the process output.
file(GLOB bad_inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/badInput/*.in)
foreach(in ${bad_inputs})
  get_filename_component(name ${in} NAME_WE)
  file(STRINGS ${in} first LIMIT_COUNT 1)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${in})  # an edited expectation reconfigures
  string(REGEX REPLACE "^# expect: " "" expect "${first}")
  add_test(NAME liggghts.badInput.${name} COMMAND denseLiggghts -in ${in} -log none
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(liggghts.badInput.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${expect}"
                       LABELS "liggghts;badInput" TIMEOUT 30)
endforeach()

# Serial against mpirun -np 2: the same trajectories (tests/liggghts/mpi/compare_serial_np2.sh).
add_test(NAME liggghts.mpi.serialMatchesTwoRanks
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi/compare_serial_np2.sh $<TARGET_FILE:denseLiggghts>)
set_tests_properties(liggghts.mpi.serialMatchesTwoRanks PROPERTIES LABELS "liggghts;mpi" TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "PASS" RUN_SERIAL TRUE)

# Tangential contact history kept through neighbour-list builds and run set-ups (history/run_history.sh).
add_test(NAME liggghts.contactHistoryKeptAcrossBuilds
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/history/run_history.sh $<TARGET_FILE:denseLiggghts>)
set_tests_properties(liggghts.contactHistoryKeptAcrossBuilds PROPERTIES LABELS "liggghts" TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL")
