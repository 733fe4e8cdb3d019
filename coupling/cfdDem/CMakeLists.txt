# libdenseCfdDem: the OpenFOAM-free half of the CFD-DEM coupling (what the DEM side reads of the gas, the
# particle <-> cell map, and the rank-to-rank particle exchange of parallel runs, which needs MPI).
find_package(MPI REQUIRED COMPONENTS C)
file(GLOB_RECURSE cfddem_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(denseCfdDem SHARED ${cfddem_sources})
target_include_directories(denseCfdDem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(denseCfdDem PUBLIC OMPI_SKIP_MPICXX)
target_link_libraries(denseCfdDem PUBLIC denseBed::closures MPI::MPI_C)
add_library(denseBed::cfdDem ALIAS denseCfdDem)
