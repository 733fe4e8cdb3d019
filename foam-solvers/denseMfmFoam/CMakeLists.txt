# denseMfmFoam: Multi-Fluid Model (N species, revised Enskog) solver; closures from the closures
# library, numerics from the phase-system core shared with denseTfmFoam (docs/mfm.md).
add_executable(denseMfmFoam denseMfmFoam.C)
target_include_directories(denseMfmFoam PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${CMAKE_CURRENT_SOURCE_DIR}/../src/fvTools
                           ${CMAKE_CURRENT_SOURCE_DIR}/../src/denseFoamModels/closureFields
                           ${CMAKE_CURRENT_SOURCE_DIR}/../src/densePhaseSystem)
target_link_libraries(denseMfmFoam PRIVATE OpenFOAM::core denseBed::closures)
target_compile_options(denseMfmFoam PRIVATE -Wno-unused-parameter -Wno-old-style-cast)
