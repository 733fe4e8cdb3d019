# libdenseAnalysis: readers (LIGGGHTS dumps, OpenFOAM fields/meshes, PNG/JPEG), quantities (heights,
# segregation, granular temperature, bubbles, spectra), the digital image analysis and the CSV/HDF5/XDMF
# outputs (docs/analysis.md).
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
file(GLOB_RECURSE analysis_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(denseAnalysis SHARED ${analysis_sources})
add_library(denseBed::analysis ALIAS denseAnalysis)
target_include_directories(denseAnalysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(denseAnalysis PUBLIC denseBed::closures PRIVATE PNG::PNG JPEG::JPEG ${HDF5_C_LIBRARIES})
target_include_directories(denseAnalysis PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(denseAnalysis PRIVATE ${HDF5_C_DEFINITIONS})
