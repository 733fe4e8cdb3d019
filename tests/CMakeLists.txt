# GoogleTest suites, registered with ctest one test per case, labelled by layer.
find_package(GTest REQUIRED)
include(GoogleTest)

# closures: tests/closures/<family>/*Test.cpp, one executable for the whole library.
file(GLOB_RECURSE closure_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/closures/*Test.cpp)
add_executable(closuresTests ${closure_tests})
target_link_libraries(closuresTests PRIVATE denseBed::closures GTest::gmock GTest::gtest_main)
target_compile_definitions(closuresTests PRIVATE
  DENSEBED_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/closures/data")
gtest_discover_tests(closuresTests PROPERTIES LABELS closures DISCOVERY_TIMEOUT 60)

# CLI: run the installed tool as a user would, and check what it prints.
add_subdirectory(cli)

# LIGGGHTS styles.
add_subdirectory(liggghts)

# The OpenFOAM-free coupling core.
file(GLOB_RECURSE cfddem_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cfdDem/*Test.cpp)
add_executable(cfdDemTests ${cfddem_tests})
target_link_libraries(cfdDemTests PRIVATE denseBed::cfdDem GTest::gmock GTest::gtest_main)
gtest_discover_tests(cfdDemTests PROPERTIES LABELS cfdDem DISCOVERY_TIMEOUT 60)
add_subdirectory(analysis)
add_subdirectory(foamModels)

# denseDemFoam cases.
add_subdirectory(denseDemFoam)

add_subdirectory(denseTfmFoam)
add_subdirectory(denseMfmFoam)

# The bad-input table and the kill-during-write test (issue "Reliability").
add_subdirectory(badInput)

# Tutorial smoke runs.
add_subdirectory(tutorials)

# np = 1 against np = 2 (issue "Reliability").
add_subdirectory(mpi)

# Numerical-stability stress runs (issue "Fast and accurate" §3), label stress.
add_subdirectory(stress)
