# denseDemFoam: CFD-DEM (OpenFOAM v1912 gas + LIGGGHTS in the same process).
set(_cfdDem ${CMAKE_CURRENT_SOURCE_DIR}/../src/cfdDemModels/cfdDemCoupling)
add_executable(denseDemFoam denseDemFoam.C ${_cfdDem}/cfdDemCoupling.C)
target_include_directories(denseDemFoam PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_CURRENT_SOURCE_DIR}/../src/fvTools ${_cfdDem})
target_link_libraries(denseDemFoam PRIVATE OpenFOAM::core denseBed::liggghtsStyles denseBed::cfdDem)
target_compile_options(denseDemFoam PRIVATE -Wno-unused-parameter -Wno-old-style-cast)
