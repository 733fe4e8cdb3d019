# The denseBed command-line tool: closures as tables (umf, contact, drag, bubble-model).
file(GLOB cli_commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp)
add_executable(denseBed denseBed.cpp CliArgs.cpp ${cli_commands})
target_include_directories(denseBed PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(denseBed PRIVATE denseBed::closures denseBed::analysis)
target_compile_definitions(denseBed PRIVATE DENSEBED_PLOT_DIR="${PROJECT_SOURCE_DIR}/tools/plot")
