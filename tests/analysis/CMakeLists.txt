# Analysis toolkit (tools/analysis): synthetic inputs with known answers, corrupt files.
file(GLOB analysis_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
add_executable(analysisTests ${analysis_tests})
target_link_libraries(analysisTests PRIVATE denseAnalysis GTest::gmock GTest::gtest_main)
gtest_discover_tests(analysisTests PROPERTIES LABELS analysis DISCOVERY_TIMEOUT 60)
