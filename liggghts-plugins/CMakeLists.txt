# denseBed's LIGGGHTS styles, registered at run time into Debian's libliggghts 3.8.0 (platform.md §3),
# and the denseLiggghts driver.
find_package(MPI REQUIRED COMPONENTS C)
find_library(LIGGGHTS_LIBRARY liggghts REQUIRED)
find_path(LIGGGHTS_INCLUDE_DIR lammps.h PATHS /usr/include/liggghts REQUIRED)

file(GLOB plugin_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/registerStyles.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/styles/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/coupling/*.cpp)
add_library(denseLiggghtsStyles SHARED ${plugin_sources})
add_library(denseBed::liggghtsStyles ALIAS denseLiggghtsStyles)
target_include_directories(denseLiggghtsStyles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(denseLiggghtsStyles SYSTEM PUBLIC ${LIGGGHTS_INCLUDE_DIR})
# Debian's build: no Superquadric flag, default LAMMPS_SMALLBIG (platform.md §3).
target_compile_definitions(denseLiggghtsStyles PUBLIC OMPI_SKIP_MPICXX)
target_compile_options(denseLiggghtsStyles PRIVATE -Wno-unused-parameter)
target_link_libraries(denseLiggghtsStyles PUBLIC denseBed::closures denseBed::cfdDem ${LIGGGHTS_LIBRARY} MPI::MPI_C)

add_executable(denseLiggghts denseLiggghts/main.cpp)
target_link_libraries(denseLiggghts PRIVATE denseLiggghtsStyles)
